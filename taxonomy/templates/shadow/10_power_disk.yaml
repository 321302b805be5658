# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 10_power_disk
joint_units: rad
joints: {rh_FFJ4: -0.038701, rh_FFJ3: 0.007134, rh_FFJ2: 1.5708, rh_FFJ1: 0.167926, rh_MFJ4: -0.010204, rh_MFJ3: -0.049785,
  rh_MFJ2: 1.5708, rh_MFJ1: 0.075268, rh_RFJ4: -0.060936, rh_RFJ3: 0.035344, rh_RFJ2: 1.378732, rh_RFJ1: 0.308707,
  rh_LFJ5: 0.030254, rh_LFJ4: 0.0, rh_LFJ3: 0.02106, rh_LFJ2: 1.5708, rh_LFJ1: 0.236338, rh_THJ5: 0.773367, rh_THJ4: 0.620828,
  rh_THJ3: -0.20944, rh_THJ2: -0.345284, rh_THJ1: 1.5708}
contacts:
- link: rh_ffmiddle
  point: [-0.004636, -0.007714, 0.013023]
  normal: [-0.515154, -0.857097, 0.0]
- link: rh_ffdistal
  point: [-0.005414, -0.005785, 0.01871]
  normal: [-0.539286, -0.822112, 0.182491]
- link: rh_mfmiddle
  point: [-0.000898, -0.008939, 0.025537]
  normal: [-0.099809, -0.993213, 0.059715]
- link: rh_mfdistal
  point: [-0.00271, -0.007087, 0.015286]
  normal: [-0.032136, -0.996464, 0.077627]
- link: rh_rfmiddle
  point: [0.003558, -0.008267, 0.01929]
  normal: [0.395307, -0.918549, 0.0]
- link: rh_rfdistal
  point: [0.003969, -0.006404, 0.018892]
  normal: [0.274536, -0.94658, 0.169165]
- link: rh_lfmiddle
  point: [0.006678, -0.006034, 0.016355]
  normal: [0.741991, -0.67041, 0.0]
- link: rh_lfdistal
  point: [0.006887, -0.004643, 0.017292]
  normal: [0.774852, -0.615016, 0.146151]
- link: rh_thdistal
  point: [0.007724, -0.004114, 0.025101]
  normal: [0.729173, -0.638398, 0.246486]
- link: rh_thmiddle
  point: [-0.006442, -0.006256, 0.002396]
  normal: [-0.715758, -0.695118, -0.067094]
- link: rh_palm
  point: [0.006, -0.012, 0.086997]
  normal: [0.0, -1.0, 0.0]
n_evo: 0
notes: a virtual puck (4.2 cm radius, 3.6 cm thick) on the palm, fingers hooked over its rim, thumb on its side
