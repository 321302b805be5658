# Authored by tools/author_templates.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: fingertip
joint_units: rad
joints: {rh_FFJ4: -0.349066, rh_FFJ3: 0.580092, rh_FFJ2: 0.804347, rh_FFJ1: 0.82086, rh_MFJ4: -0.349066, rh_MFJ3: 0.269012,
  rh_MFJ2: 0.832172, rh_MFJ1: 0.902899, rh_RFJ4: -0.349066, rh_RFJ3: 0.229075, rh_RFJ2: 0.938018, rh_RFJ1: 0.972444,
  rh_LFJ5: 0.210463, rh_LFJ4: -0.004244, rh_LFJ3: 1.180067, rh_LFJ2: 0.592342, rh_LFJ1: 0.468302, rh_THJ5: 0.360558,
  rh_THJ4: 0.820492, rh_THJ3: 0.011371, rh_THJ2: 0.097114, rh_THJ1: 0.454439}
contacts:
- link: rh_ffdistal
  point: [-0.00585, -0.001417, 0.028853]
  normal: [-0.812866, -0.38613, 0.436064]
- link: rh_mfdistal
  point: [-0.002889, -0.002633, 0.030473]
  normal: [-0.263648, -0.628932, 0.731392]
- link: rh_rfdistal
  point: [0.003629, -0.001208, 0.031058]
  normal: [0.390145, -0.396185, 0.831158]
- link: rh_lfdistal
  point: [0.007407, 0.005113, 0.005752]
  normal: [0.674741, 0.593977, -0.438082]
- link: rh_thdistal
  point: [0.007106, -0.003304, 0.02873]
  normal: [0.689858, -0.657506, 0.302955]
n_evo: 0
notes: all five distal pads on a virtual sphere of radius 4.5 cm (the type-unaware fingertip grasp)
