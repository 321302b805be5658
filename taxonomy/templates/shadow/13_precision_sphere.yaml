# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 13_precision_sphere
joint_units: rad
joints: {rh_FFJ4: -0.349066, rh_FFJ3: 0.47437, rh_FFJ2: 0.840746, rh_FFJ1: 0.840746, rh_MFJ4: -0.345055, rh_MFJ3: 0.200764,
  rh_MFJ2: 0.90411, rh_MFJ1: 0.90411, rh_RFJ4: -0.349066, rh_RFJ3: 0.105366, rh_RFJ2: 0.971374, rh_RFJ1: 0.971374,
  rh_LFJ5: 0.0, rh_LFJ4: -0.349066, rh_LFJ3: 0.438059, rh_LFJ2: 0.898045, rh_LFJ1: 0.898045, rh_THJ5: 0.856834,
  rh_THJ4: 0.859576, rh_THJ3: -0.04506, rh_THJ2: -0.620976, rh_THJ1: 0.397127}
contacts:
- link: rh_ffdistal
  point: [-0.005043, -0.001713, 0.029743]
  normal: [-0.653255, -0.462649, 0.599345]
- link: rh_mfdistal
  point: [-0.002826, -0.002047, 0.030936]
  normal: [-0.253338, -0.532337, 0.807736]
- link: rh_rfdistal
  point: [0.002711, -0.001403, 0.031319]
  normal: [0.244849, -0.426094, 0.870915]
- link: rh_lfdistal
  point: [0.005595, -0.000423, 0.029772]
  normal: [0.768732, -0.249025, 0.5891]
- link: rh_thdistal
  point: [0.009069, -0.00341, 0.021693]
  normal: [0.881102, -0.44221, 0.167659]
n_evo: 0
notes: the five distal pads on a virtual 4.5 cm-radius ball
