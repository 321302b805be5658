# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 13_precision_sphere
joint_units: rad
joints: {rh_FFJ4: -0.349066, rh_FFJ3: 0.363683, rh_FFJ2: 1.403595, rh_FFJ1: 0.0, rh_MFJ4: -0.33012, rh_MFJ3: 0.082285,
  rh_MFJ2: 1.506394, rh_MFJ1: 0.0, rh_RFJ4: -0.349066, rh_RFJ3: -0.009907, rh_RFJ2: 1.5708, rh_RFJ1: 0.045901, rh_LFJ5: 0.0,
  rh_LFJ4: -0.349066, rh_LFJ3: 0.30899, rh_LFJ2: 1.473724, rh_LFJ1: 0.0, rh_THJ5: 0.856834, rh_THJ4: 0.859576, rh_THJ3: -0.04506,
  rh_THJ2: -0.620976, rh_THJ1: 0.397127}
contacts:
- link: rh_ffdistal
  point: [-0.005225, -0.002711, 0.028392]
  normal: [-0.681708, -0.621759, 0.385603]
- link: rh_mfdistal
  point: [-0.002833, -0.003643, 0.029346]
  normal: [-0.205824, -0.810847, 0.547871]
- link: rh_rfdistal
  point: [0.0029, -0.003167, 0.029917]
  normal: [0.282111, -0.752802, 0.594729]
- link: rh_lfdistal
  point: [0.005446, -0.00212, 0.028725]
  normal: [0.735449, -0.52078, 0.433479]
- link: rh_thdistal
  point: [0.009069, -0.00341, 0.021693]
  normal: [0.881102, -0.44221, 0.167659]
n_evo: 0
notes: the five distal pads on a virtual 4.5 cm-radius ball
