# Authored by tools/templates/author_allegro.py; review with `dexonomy templates check`.
schema_version: 1
hand: allegro
type: 4_adducted_thumb
joint_units: rad
joints: {ffj0: -0.06808, ffj1: 1.526296, ffj2: 1.019204, ffj3: 0.783739, mfj0: -0.0, mfj1: 1.61, mfj2: 0.864297,
  mfj3: 1.024324, rfj0: -0.24003, rfj1: 1.506309, rfj2: 0.769653, rfj3: 1.245392, thj0: 0.263, thj1: -0.105, thj2: 0.118186,
  thj3: 0.596207}
contacts:
- link: ff_proximal
  point: [0.0098, 0.002868, 0.035007]
  normal: [1.0, 0.0, 0.0]
- link: ff_tip
  point: [0.011966, -0.000906, 0.012394]
  normal: [0.997143, -0.075538, 0.0]
- link: mf_proximal
  point: [0.0098, 0.0, 0.038071]
  normal: [1.0, 0.0, 0.0]
- link: mf_tip
  point: [0.012, -0.0, 0.018188]
  normal: [1.0, 0.0, 0.0]
- link: rf_proximal
  point: [0.0098, 0.000192, 0.035476]
  normal: [1.0, 0.0, 0.0]
- link: rf_tip
  point: [0.011862, -0.001817, 0.026998]
  normal: [0.988467, -0.151433, 0.0]
- link: th_tip
  point: [0.008537, 0.007306, 0.047212]
  normal: [0.71141, 0.608858, 0.350981]
- link: palm
  point: [0.0111, 0.0, -0.01928]
  normal: [1.0, 0.0, 0.0]
n_evo: 0
notes: palm, proximal and distal phalanges of index, middle and ring round a virtual cylinder of radius 2.5 cm,
  the adducted thumb's pad along its side
