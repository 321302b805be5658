# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 11_power_sphere
joint_units: rad
joints: {rh_FFJ4: -0.044901, rh_FFJ3: 0.803633, rh_FFJ2: 0.605094, rh_FFJ1: 0.605094, rh_MFJ4: -0.07834, rh_MFJ3: 0.764094,
  rh_MFJ2: 0.522038, rh_MFJ1: 0.522038, rh_RFJ4: -0.120876, rh_RFJ3: 0.717302, rh_RFJ2: 0.516042, rh_RFJ1: 0.516042,
  rh_LFJ5: 0.0, rh_LFJ4: -0.222363, rh_LFJ3: 0.755209, rh_LFJ2: 0.607414, rh_LFJ1: 0.607414, rh_THJ5: 0.639553,
  rh_THJ4: 0.952501, rh_THJ3: -0.20944, rh_THJ2: -0.698132, rh_THJ1: 1.102018}
contacts:
- link: rh_ffmiddle
  point: [-0.005012, -0.007432, 0.025805]
  normal: [-0.55692, -0.825738, 0.089426]
- link: rh_ffdistal
  point: [-0.005481, -0.004931, 0.021937]
  normal: [-0.606044, -0.761518, 0.229784]
- link: rh_mfmiddle
  point: [-0.001554, -0.008865, 0.024015]
  normal: [-0.172631, -0.984987, 0.0]
- link: rh_mfdistal
  point: [-0.00304, -0.006452, 0.019815]
  normal: [-0.14099, -0.975767, 0.167335]
- link: rh_rfmiddle
  point: [0.001538, -0.008868, 0.023186]
  normal: [0.170912, -0.985286, 0.0]
- link: rh_rfdistal
  point: [0.003077, -0.00661, 0.018837]
  normal: [0.133966, -0.977802, 0.161111]
- link: rh_lfmiddle
  point: [0.00491, -0.007507, 0.025729]
  normal: [0.545601, -0.834118, 0.081036]
- link: rh_lfdistal
  point: [0.005401, -0.004903, 0.022092]
  normal: [0.606914, -0.762512, 0.224122]
- link: rh_thdistal
  point: [0.009043, -0.004958, 0.01665]
  normal: [0.83485, -0.537729, 0.117785]
- link: rh_thmiddle
  point: [-0.005201, -0.007345, 0.016269]
  normal: [-0.57787, -0.816129, 0.0]
n_evo: 0
notes: middle and distal phalanges of every finger and the thumb round a virtual 4.5 cm-radius ball
