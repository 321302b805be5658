# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 15_fixed_hook
joint_units: rad
joints: {rh_FFJ4: 0.039467, rh_FFJ3: 1.449577, rh_FFJ2: 1.413523, rh_FFJ1: 1.153288, rh_MFJ4: 0.08264, rh_MFJ3: 1.5708,
  rh_MFJ2: 1.328758, rh_MFJ1: 1.034498, rh_RFJ4: -0.080771, rh_RFJ3: 1.5708, rh_RFJ2: 1.321132, rh_RFJ1: 1.07361,
  rh_LFJ5: 0.0, rh_LFJ4: -0.051323, rh_LFJ3: 1.493873, rh_LFJ2: 1.37202, rh_LFJ1: 1.183434, rh_THJ5: 0.349485, rh_THJ4: 0.602388,
  rh_THJ3: -0.20944, rh_THJ2: -0.348186, rh_THJ1: 0.5}
contacts:
- link: rh_ffproximal
  point: [0.000798, -0.008965, 0.022669]
  normal: [0.08872, -0.996057, 0.0]
- link: rh_ffmiddle
  point: [0.000298, -0.008995, 0.017002]
  normal: [0.033061, -0.999453, 0.0]
- link: rh_ffdistal
  point: [-0.001675, -0.006698, 0.018507]
  normal: [-0.00013, -0.989328, 0.145704]
- link: rh_mfproximal
  point: [0.000519, -0.008985, 0.025]
  normal: [0.057677, -0.998335, 0.0]
- link: rh_mfmiddle
  point: [0.000182, -0.008998, 0.019565]
  normal: [0.020253, -0.999795, 0.0]
- link: rh_mfdistal
  point: [-0.000916, -0.006835, 0.017572]
  normal: [0.000159, -0.989426, 0.145041]
- link: rh_rfproximal
  point: [0.000529, -0.008984, 0.025]
  normal: [0.058816, -0.998269, 0.0]
- link: rh_rfmiddle
  point: [0.000184, -0.008998, 0.0187]
  normal: [0.020477, -0.99979, 0.0]
- link: rh_rfdistal
  point: [-0.000966, -0.006799, 0.017816]
  normal: [0.000159, -0.989426, 0.145041]
- link: rh_lfproximal
  point: [0.000718, -0.008971, 0.023454]
  normal: [0.079739, -0.996816, 0.0]
- link: rh_lfmiddle
  point: [0.000256, -0.008996, 0.016448]
  normal: [0.028495, -0.999594, 0.0]
- link: rh_lfdistal
  point: [-0.001492, -0.00666, 0.018761]
  normal: [-0.00013, -0.989328, 0.145704]
- link: rh_thmiddle
  point: [-0.00862, 0.002587, 0.012055]
  normal: [-0.957811, 0.2874, 0.0]
- link: rh_palm
  point: [-0.010562, -0.012, 0.070416]
  normal: [0.0, -1.0, 0.0]
n_evo: 0
notes: the four fingers hooked round a virtual 1.2 cm-radius handle against the palm, thumb middle phalanx on it
