# Authored by tools/templates/author_allegro.py; review with `dexonomy templates check`.
schema_version: 1
hand: allegro
type: 7_prismatic_3_finger
joint_units: rad
joints: {ffj0: -0.170086, ffj1: -0.055606, ffj2: 1.360211, ffj3: 0.551854, mfj0: 0.0001, mfj1: 0.687164, mfj2: 0.508017,
  mfj3: 0.710905, rfj0: 0.170088, rfj1: -0.055606, rfj2: 1.360212, rfj3: 0.551853, thj0: 1.251861, thj1: 0.025877,
  thj2: 1.131806, thj3: -0.01534}
contacts:
- link: ff_tip
  point: [0.010596, 0.001726, 0.034361]
  normal: [0.883033, 0.143798, 0.446737]
- link: mf_tip
  point: [0.011998, 1.0e-06, 0.008786]
  normal: [0.999841, 6.1e-05, -0.017846]
- link: rf_tip
  point: [0.010596, -0.001726, 0.034361]
  normal: [0.883033, -0.143799, 0.446738]
- link: th_tip
  point: [0.008997, 0.003711, 0.05002]
  normal: [0.749753, 0.30925, 0.585008]
n_evo: 0
notes: index, middle and ring tip pads opposed by the thumb tip across a virtual bar of radius 2 cm
