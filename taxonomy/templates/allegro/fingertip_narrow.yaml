# Authored by tools/author_templates.py; review with `dexonomy templates check`.
schema_version: 1
hand: allegro
type: fingertip
joint_units: rad
joints: {ffj0: -0.205515, ffj1: 0.851921, ffj2: 0.70921, ffj3: 0.593886, mfj0: 0.0, mfj1: 0.606458, mfj2: 0.781068,
  mfj3: 0.736476, rfj0: 0.205515, rfj1: 0.851921, rfj2: 0.70921, rfj3: 0.593886, thj0: 1.396, thj1: 0.043991, thj2: 0.918085,
  thj3: 0.042366}
contacts:
- link: ff_tip
  point: [0.006218, -0.009593, 0.03265]
  normal: [0.518155, -0.799384, 0.304141]
- link: mf_tip
  point: [0.009856, 0.0, 0.035845]
  normal: [0.82134, 0.0, 0.570439]
- link: rf_tip
  point: [0.006218, 0.009593, 0.03265]
  normal: [0.518155, 0.799384, 0.304141]
- link: th_tip
  point: [0.004471, 0.010715, 0.046034]
  normal: [0.372599, 0.892887, 0.252828]
n_evo: 0
notes: four fingertip pads on a virtual sphere of radius 3 cm
