# Authored by tools/templates/author_allegro.py; review with `dexonomy templates check`.
schema_version: 1
hand: allegro
type: 1_large_diameter
joint_units: rad
joints: {ffj0: 0.074573, ffj1: 0.705415, ffj2: 0.805517, ffj3: 0.335205, mfj0: 0.0, mfj1: 0.764561, mfj2: 0.811655,
  mfj3: 0.194162, rfj0: -0.074573, rfj1: 0.705415, rfj2: 0.805517, rfj3: 0.335204, thj0: 1.395999, thj1: -0.10454,
  thj2: 0.247126, thj3: 0.432616}
contacts:
- link: ff_proximal
  point: [0.0098, 2.6e-05, 0.026771]
  normal: [1.0, 0.0, 0.0]
- link: ff_medial
  point: [0.0098, 0.003806, 0.024527]
  normal: [1.0, 0.0, 0.0]
- link: ff_tip
  point: [0.011938, 0.001149, 0.008608]
  normal: [0.99487, 0.095729, -0.032695]
- link: mf_proximal
  point: [0.0098, -0.0, 0.028225]
  normal: [1.0, 0.0, 0.0]
- link: mf_medial
  point: [0.0098, -0.0, 0.025612]
  normal: [1.0, 0.0, 0.0]
- link: mf_tip
  point: [0.011843, 0.0, 0.007063]
  normal: [0.986893, 0.0, -0.161377]
- link: rf_proximal
  point: [0.0098, -2.6e-05, 0.026771]
  normal: [1.0, 0.0, 0.0]
- link: rf_medial
  point: [0.0098, -0.003806, 0.024527]
  normal: [1.0, 0.0, 0.0]
- link: rf_tip
  point: [0.011938, -0.001149, 0.008608]
  normal: [0.99487, -0.095729, -0.032697]
- link: th_tip
  point: [0.011709, 0.001416, 0.024788]
  normal: [0.975754, 0.117994, -0.184342]
- link: th_distal
  point: [0.0098, 0.01375, 0.013428]
  normal: [0.707105, 0.707109, 0.0]
- link: palm
  point: [0.0111, 0.0, -0.003899]
  normal: [1.0, 0.0, 0.0]
n_evo: 0
notes: palm, three phalanges of index, middle and ring and the thumb's distal links round a virtual cylinder of
  radius 5 cm
