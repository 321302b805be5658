# Authored by tools/templates/author_allegro.py; review with `dexonomy templates check`.
schema_version: 1
hand: allegro
type: 7_prismatic_3_finger
joint_units: rad
joints: {ffj0: -0.240921, ffj1: -0.189376, ffj2: 1.560318, ffj3: 0.393336, mfj0: -0.00014, mfj1: 0.621595, mfj2: 0.634903,
  mfj3: 0.749363, rfj0: 0.240924, rfj1: -0.189376, rfj2: 1.560318, rfj3: 0.393336, thj0: 1.386934, thj1: -0.104929,
  thj2: 1.229853, thj3: -0.161105}
contacts:
- link: ff_tip
  point: [0.010724, 0.002186, 0.03392]
  normal: [0.893695, 0.182205, 0.410013]
- link: mf_tip
  point: [0.012, -1.0e-06, 0.009238]
  normal: [1.0, -8.8e-05, 0.0]
- link: rf_tip
  point: [0.010724, -0.002186, 0.03392]
  normal: [0.893694, -0.182207, 0.410014]
- link: th_tip
  point: [0.009035, 0.005358, 0.048803]
  normal: [0.75288, 0.446493, 0.483545]
n_evo: 0
notes: index, middle and ring tip pads opposed by the thumb tip across a virtual bar of radius 2 cm
