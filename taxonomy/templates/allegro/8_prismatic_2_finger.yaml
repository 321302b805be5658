# Authored by tools/templates/author_allegro.py; review with `dexonomy templates check`.
schema_version: 1
hand: allegro
type: 8_prismatic_2_finger
joint_units: rad
joints: {ffj0: 0.469614, ffj1: -0.034606, ffj2: 1.702729, ffj3: -0.207772, mfj0: 0.00012, mfj1: 0.803172, mfj2: 0.34942,
  mfj3: 1.154663, rfj0: -0.0, rfj1: 1.450006, rfj2: 1.367009, rfj3: 1.0, thj0: 1.395681, thj1: -0.105, thj2: 1.304405,
  thj3: -0.161996}
contacts:
- link: ff_tip
  point: [0.011608, -0.002305, 0.030986]
  normal: [0.967327, -0.192099, 0.16546]
- link: mf_tip
  point: [0.012, 1.0e-06, 0.015179]
  normal: [1.0, 6.8e-05, 0.0]
- link: th_tip
  point: [0.005583, 0.006786, 0.051171]
  normal: [0.465279, 0.565539, 0.680942]
n_evo: 0
notes: index and middle tip pads opposed by the thumb tip across a virtual bar of radius 1.5 cm; ring folded
