# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 19_distal_type
joint_units: rad
joints: {rh_FFJ4: -0.0, rh_FFJ3: 0.440961, rh_FFJ2: 1.5708, rh_FFJ1: 1.5708, rh_MFJ4: -0.020521, rh_MFJ3: 0.30187,
  rh_MFJ2: 1.486199, rh_MFJ1: 1.486199, rh_RFJ4: 0.103534, rh_RFJ3: 0.184964, rh_RFJ2: 1.35076, rh_RFJ1: 1.35076,
  rh_LFJ5: 0.0, rh_LFJ4: 0.0, rh_LFJ3: 1.5, rh_LFJ2: 1.35, rh_LFJ1: 1.35, rh_THJ5: 1.0472, rh_THJ4: 0.527172, rh_THJ3: -0.20944,
  rh_THJ2: -0.239499, rh_THJ1: 0.0}
contacts:
- link: rh_mfproximal
  point: [-0.000309, -0.008995, 0.027181]
  normal: [-0.034386, -0.999409, 0.0]
- link: rh_mfdistal
  point: [0.001745, -0.006805, 0.017775]
  normal: [0.000159, -0.989426, 0.145041]
- link: rh_rfproximal
  point: [0.000743, -0.008969, 0.036324]
  normal: [0.082565, -0.996586, 0.0]
- link: rh_rfdistal
  point: [0.002564, -0.007338, 0.009383]
  normal: [0.0, -1.0, -0.00017]
- link: rh_ffmiddle
  point: [-0.002399, -0.008674, 0.011849]
  normal: [-0.266528, -0.963827, 0.0]
- link: rh_thmiddle
  point: [-0.00751, 0.001846, 0.036339]
  normal: [-0.751042, 0.184612, 0.63392]
n_evo: 0
notes: a virtual 7 mm-radius scissors handle clamped between the proximal and distal phalanges of the middle and
  ring fingers, index and thumb middle phalanges on it; little finger folded
