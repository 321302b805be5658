# Authored by tools/templates/author_allegro.py; review with `dexonomy templates check`.
schema_version: 1
hand: allegro
type: 31_ring
joint_units: rad
joints: {ffj0: -0.035017, ffj1: 1.518557, ffj2: 1.326738, ffj3: 0.679646, mfj0: 0.1921, mfj1: 1.61, mfj2: -0.169722,
  mfj3: 0.3, rfj0: 0.0, rfj1: 0.3, rfj2: 0.3, rfj3: 0.3, thj0: 0.790648, thj1: 0.340887, thj2: 0.453637, thj3: 1.444114}
contacts:
- link: ff_proximal
  point: [0.0098, 0.001988, 0.030852]
  normal: [1.0, 0.0, 0.0]
- link: ff_medial
  point: [0.0098, 0.00033, 0.024413]
  normal: [1.0, 0.0, 0.0]
- link: ff_tip
  point: [0.011965, -0.000848, 0.008654]
  normal: [0.997086, -0.070633, -0.028821]
- link: mf_proximal
  point: [0.0098, -0.001214, 0.034043]
  normal: [1.0, 0.0, 0.0]
- link: th_tip
  point: [0.010279, -0.005753, 0.04529]
  normal: [0.856601, -0.479388, 0.190845]
- link: th_distal
  point: [0.0098, -0.01375, 0.0314]
  normal: [0.577343, -0.577369, 0.577339]
- link: palm
  point: [0.0111, 0.0, -0.014278]
  normal: [1.0, 0.0, 0.0]
n_evo: 0
notes: index wrapped round a virtual cylinder of radius 2 cm against the thumb, middle proximal and palm support
