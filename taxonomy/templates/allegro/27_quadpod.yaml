# Authored by tools/templates/author_allegro.py; review with `dexonomy templates check`.
schema_version: 1
hand: allegro
type: 27_quadpod
joint_units: rad
joints: {ffj0: -0.167626, ffj1: 0.553095, ffj2: 0.255596, ffj3: 1.416233, mfj0: 0.30612, mfj1: -0.196, mfj2: 1.247929,
  mfj3: 0.616387, rfj0: 0.47, rfj1: 0.130835, rfj2: 1.556167, rfj3: -0.227, thj0: 1.396, thj1: 0.004, thj2: 1.425151,
  thj3: -0.161978}
contacts:
- link: ff_tip
  point: [0.009183, -0.007725, 0.028437]
  normal: [0.765237, -0.643749, 0.0]
- link: mf_tip
  point: [0.011515, -0.001228, 0.032147]
  normal: [0.959563, -0.102368, 0.26222]
- link: rf_tip
  point: [0.007317, 0.009496, 0.029526]
  normal: [0.60978, 0.791356, 0.043866]
- link: th_tip
  point: [0.005081, 0.006723, 0.051543]
  normal: [0.423406, 0.560279, 0.711909]
n_evo: 0
notes: index, middle, ring and thumb tips on a virtual sphere of radius 2.5 cm
