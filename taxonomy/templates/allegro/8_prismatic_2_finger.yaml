# Authored by tools/templates/author_allegro.py; review with `dexonomy templates check`.
schema_version: 1
hand: allegro
type: 8_prismatic_2_finger
joint_units: rad
joints: {ffj0: 0.322518, ffj1: -0.049382, ffj2: 1.562003, ffj3: 0.135931, mfj0: -0.0, mfj1: 0.745428, mfj2: 0.50847,
  mfj3: 1.036411, rfj0: -0.0, rfj1: 1.462607, rfj2: 1.328912, rfj3: 1.0, thj0: 1.021105, thj1: 0.034739, thj2: 1.325282,
  thj3: -0.015622}
contacts:
- link: ff_tip
  point: [0.011732, -0.000977, 0.031326]
  normal: [0.977653, -0.08144, 0.193811]
- link: mf_tip
  point: [0.012, -0.0, 0.012824]
  normal: [1.0, -0.0, 0.0]
- link: th_tip
  point: [0.002351, 0.006827, 0.052585]
  normal: [0.195915, 0.568883, 0.798743]
n_evo: 0
notes: index and middle tip pads opposed by the thumb tip across a virtual bar of radius 1.5 cm; ring folded
