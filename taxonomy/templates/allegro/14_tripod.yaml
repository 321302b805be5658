# Authored by tools/templates/author_allegro.py; review with `dexonomy templates check`.
schema_version: 1
hand: allegro
type: 14_tripod
joint_units: rad
joints: {ffj0: -0.010475, ffj1: 0.442495, ffj2: 0.520792, ffj3: 1.361148, mfj0: 0.294567, mfj1: -0.196, mfj2: 1.629996,
  mfj3: 0.025358, rfj0: -0.0, rfj1: 1.2, rfj2: 1.2, rfj3: 1.0, thj0: 1.396, thj1: -0.09263, thj2: 1.470415, thj3: -0.121146}
contacts:
- link: ff_tip
  point: [0.010301, -0.006155, 0.024364]
  normal: [0.858428, -0.512934, 0.0]
- link: mf_tip
  point: [0.010783, 0.005263, 0.029149]
  normal: [0.898611, 0.438571, 0.012408]
- link: th_tip
  point: [0.002767, 0.005649, 0.053219]
  normal: [0.230565, 0.470791, 0.851584]
n_evo: 0
notes: index, middle and thumb tips on a virtual sphere of radius 2 cm; ring folded
