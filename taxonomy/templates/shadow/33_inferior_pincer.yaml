# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 33_inferior_pincer
joint_units: rad
joints: {rh_FFJ4: -0.349066, rh_FFJ3: 0.872994, rh_FFJ2: 0.723656, rh_FFJ1: 0.723656, rh_MFJ4: 0.0, rh_MFJ3: 1.4,
  rh_MFJ2: 1.2, rh_MFJ1: 1.2, rh_RFJ4: 0.0, rh_RFJ3: 1.4, rh_RFJ2: 1.2, rh_RFJ1: 1.2, rh_LFJ5: 0.0, rh_LFJ4: 0.0,
  rh_LFJ3: 1.4, rh_LFJ2: 1.2, rh_LFJ1: 1.2, rh_THJ5: 0.463535, rh_THJ4: 0.722538, rh_THJ3: -0.20944, rh_THJ2: -0.532762,
  rh_THJ1: 0.444245}
contacts:
- link: rh_ffdistal
  point: [0.005978, -0.005782, 0.016351]
  normal: [0.61794, -0.773839, 0.139007]
- link: rh_ffmiddle
  point: [0.004911, -0.007534, 0.025341]
  normal: [0.5457, -0.837123, 0.037909]
- link: rh_thdistal
  point: [0.007447, -0.007475, 0.010482]
  normal: [0.53136, -0.846217, -0.039661]
- link: rh_thmiddle
  point: [-0.008124, -0.00581, 0.030498]
  normal: [-0.812374, -0.581007, 0.049791]
n_evo: 0
notes: index and thumb, distal and middle phalanges, round a virtual 2 cm-radius ball
