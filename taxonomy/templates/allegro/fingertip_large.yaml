# Authored by tools/author_templates.py; review with `dexonomy templates check`.
schema_version: 1
hand: allegro
type: fingertip
joint_units: rad
joints: {ffj0: -0.043962, ffj1: 0.753638, ffj2: 0.75595, ffj3: 0.669925, mfj0: 0.0, mfj1: 0.518366, mfj2: 0.794525,
  mfj3: 0.765879, rfj0: 0.043962, rfj1: 0.753638, rfj2: 0.75595, rfj3: 0.669925, thj0: 0.847561, thj1: 0.521707,
  thj2: 0.729776, thj3: 0.7642}
contacts:
- link: ff_tip
  point: [0.005901, -0.008449, 0.035148]
  normal: [0.491709, -0.704076, 0.512347]
- link: mf_tip
  point: [0.008456, 0.0, 0.037514]
  normal: [0.704694, 0.0, 0.709512]
- link: rf_tip
  point: [0.005901, 0.008449, 0.035148]
  normal: [0.491709, 0.704076, 0.512347]
- link: th_tip
  point: [0.004967, 0.008631, 0.049696]
  normal: [0.413887, 0.719254, 0.558006]
n_evo: 0
notes: four fingertip pads on a virtual sphere of radius 5.5 cm (larger objects)
