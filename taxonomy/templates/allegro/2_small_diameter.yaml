# Authored by tools/templates/author_allegro.py; review with `dexonomy templates check`.
schema_version: 1
hand: allegro
type: 2_small_diameter
joint_units: rad
joints: {ffj0: 0.060153, ffj1: 1.517555, ffj2: 1.62003, ffj3: 0.697257, mfj0: 0.0, mfj1: 1.61, mfj2: 1.550896, mfj3: 0.815021,
  rfj0: -0.060153, rfj1: 1.517555, rfj2: 1.62003, rfj3: 0.697257, thj0: 0.3, thj1: 0.0, thj2: 0.0, thj3: 0.0}
contacts:
- link: ff_proximal
  point: [0.0098, 0.00133, 0.02715]
  normal: [1.0, 0.0, 0.0]
- link: ff_medial
  point: [0.0098, 0.001631, 0.026956]
  normal: [1.0, 0.0, 0.0]
- link: ff_tip
  point: [0.011969, -0.000735, 0.008542]
  normal: [0.997393, -0.061238, -0.038164]
- link: mf_proximal
  point: [0.0098, -0.0, 0.029371]
  normal: [1.0, 0.0, 0.0]
- link: mf_medial
  point: [0.0098, 0.0, 0.025061]
  normal: [1.0, 0.0, 0.0]
- link: mf_tip
  point: [0.012, 0.0, 0.009141]
  normal: [1.0, 0.0, 0.0]
- link: rf_proximal
  point: [0.0098, -0.00133, 0.02715]
  normal: [1.0, 0.0, 0.0]
- link: rf_medial
  point: [0.0098, -0.001631, 0.026956]
  normal: [1.0, 0.0, 0.0]
- link: rf_tip
  point: [0.011969, 0.000735, 0.008542]
  normal: [0.997393, 0.061238, -0.038164]
- link: palm
  point: [0.0111, 0.0, -0.009588]
  normal: [1.0, 0.0, 0.0]
n_evo: 0
notes: palm and three phalanges of index, middle and ring round a virtual cylinder of radius 1.5 cm; thumb folded
  away
