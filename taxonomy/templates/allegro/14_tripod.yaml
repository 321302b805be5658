# Authored by tools/templates/author_allegro.py; review with `dexonomy templates check`.
schema_version: 1
hand: allegro
type: 14_tripod
joint_units: rad
joints: {ffj0: -0.107722, ffj1: -0.048325, ffj2: 1.313394, ffj3: 0.537776, mfj0: 0.120335, mfj1: -0.04891, mfj2: 1.33155,
  mfj3: 0.547818, rfj0: -0.0, rfj1: 1.2, rfj2: 1.2, rfj3: 1.0, thj0: 1.253914, thj1: 0.034657, thj2: 1.470087, thj3: -0.016233}
contacts:
- link: ff_tip
  point: [0.010106, -0.006471, 0.025564]
  normal: [0.842165, -0.53922, 0.0]
- link: mf_tip
  point: [0.00972, 0.007037, 0.02655]
  normal: [0.810006, 0.586421, 0.0]
- link: th_tip
  point: [0.002433, 0.005261, 0.053507]
  normal: [0.202747, 0.438384, 0.875622]
n_evo: 0
notes: index, middle and thumb tips on a virtual sphere of radius 2 cm; ring folded
