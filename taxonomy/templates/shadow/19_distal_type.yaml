# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 19_distal_type
joint_units: rad
joints: {rh_FFJ4: -0.0, rh_FFJ3: 0.440961, rh_FFJ2: 1.5708, rh_FFJ1: 0.3, rh_MFJ4: -0.021489, rh_MFJ3: 0.28645,
  rh_MFJ2: 1.501133, rh_MFJ1: 1.451875, rh_RFJ4: 0.10604, rh_RFJ3: 0.210333, rh_RFJ2: 1.278072, rh_RFJ1: 1.538789,
  rh_LFJ5: 0.0, rh_LFJ4: 0.0, rh_LFJ3: 1.5, rh_LFJ2: 1.5, rh_LFJ1: 1.2, rh_THJ5: 1.0472, rh_THJ4: 0.527172, rh_THJ3: -0.20944,
  rh_THJ2: -0.239499, rh_THJ1: 0.0}
contacts:
- link: rh_mfproximal
  point: [-0.000339, -0.008994, 0.026968]
  normal: [-0.037706, -0.999289, 0.0]
- link: rh_mfdistal
  point: [0.001696, -0.006846, 0.017494]
  normal: [5.9e-05, -0.991025, 0.133675]
- link: rh_rfproximal
  point: [0.000867, -0.008958, 0.036653]
  normal: [0.096334, -0.995349, 0.0]
- link: rh_rfdistal
  point: [0.002448, -0.007297, 0.011822]
  normal: [2.7e-05, -0.999213, 0.039669]
- link: rh_ffmiddle
  point: [-0.002399, -0.008674, 0.011849]
  normal: [-0.266528, -0.963827, 0.0]
- link: rh_thmiddle
  point: [-0.00751, 0.001846, 0.036339]
  normal: [-0.751042, 0.184612, 0.63392]
n_evo: 0
notes: a virtual 7 mm-radius scissors handle clamped between the proximal and distal phalanges of the middle and
  ring fingers, index and thumb middle phalanges on it; little finger folded
