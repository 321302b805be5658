# Authored by tools/author_templates.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 6_prismatic_4_finger
joint_units: rad
joints: {rh_FFJ4: -0.2209, rh_FFJ3: 0.620049, rh_FFJ2: 0.799339, rh_FFJ1: 0.806447, rh_MFJ4: -0.349066, rh_MFJ3: 0.334975,
  rh_MFJ2: 0.837043, rh_MFJ1: 0.899708, rh_RFJ4: -0.349066, rh_RFJ3: 0.30193, rh_RFJ2: 0.921386, rh_RFJ1: 0.96163,
  rh_LFJ5: 0.245879, rh_LFJ4: -0.076785, rh_LFJ3: 1.063084, rh_LFJ2: 0.650608, rh_LFJ1: 0.553246, rh_THJ5: 0.455505,
  rh_THJ4: 0.879769, rh_THJ3: -0.010903, rh_THJ2: 0.076141, rh_THJ1: 0.351238}
contacts:
- link: rh_ffdistal
  point: [-0.006351, -0.000983, 0.028108]
  normal: [-0.887018, -0.325125, 0.327859]
- link: rh_mfdistal
  point: [-0.002889, -0.002633, 0.030473]
  normal: [-0.263649, -0.628932, 0.731391]
- link: rh_rfdistal
  point: [0.003629, -0.001208, 0.031058]
  normal: [0.390145, -0.396185, 0.831158]
- link: rh_lfdistal
  point: [0.007726, 0.004711, 0.005753]
  normal: [0.702511, 0.369814, -0.608043]
- link: rh_thdistal
  point: [0.00752, -0.002889, 0.028594]
  normal: [0.724869, -0.631183, 0.275994]
n_evo: 0
notes: four finger pads opposed by the thumb pad, around a virtual 4 cm-radius object
