# Authored by tools/author_templates.py; review with `dexonomy templates check`.
schema_version: 1
hand: allegro
type: fingertip
joint_units: rad
joints: {ffj0: 0.128245, ffj1: 0.570826, ffj2: 0.786363, ffj3: 0.749024, mfj0: 0.0, mfj1: 0.296505, mfj2: 0.806097,
  mfj3: 0.797655, rfj0: -0.128245, rfj1: 0.570826, rfj2: 0.786363, rfj3: 0.749024, thj0: 0.998579, thj1: 1.079097,
  thj2: 0.239088, thj3: 0.609636}
contacts:
- link: ff_tip
  point: [0.006348, -0.008376, 0.034791]
  normal: [0.529004, -0.69804, 0.482591]
- link: mf_tip
  point: [0.008938, 0.0, 0.037007]
  normal: [0.744867, 0.0, 0.667213]
- link: rf_tip
  point: [0.006348, 0.008376, 0.034791]
  normal: [0.529004, 0.69804, 0.482591]
- link: th_tip
  point: [0.01104, -0.003517, 0.046121]
  normal: [0.920027, -0.293106, 0.260073]
n_evo: 0
notes: four fingertip pads on a virtual sphere of radius 8 cm, thumb turned to oppose the fingers
