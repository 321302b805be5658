# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 25_lateral_tripod
joint_units: rad
joints: {rh_FFJ4: 0.008676, rh_FFJ3: 0.506045, rh_FFJ2: 1.5708, rh_FFJ1: 0.020687, rh_MFJ4: 0.349066, rh_MFJ3: 1.335533,
  rh_MFJ2: 1.467735, rh_MFJ1: 0.6, rh_RFJ4: 0.0, rh_RFJ3: 1.2, rh_RFJ2: 1.4, rh_RFJ1: 1.0, rh_LFJ5: 0.0, rh_LFJ4: 0.0,
  rh_LFJ3: 1.2, rh_LFJ2: 1.4, rh_LFJ1: 1.0, rh_THJ5: 0.280117, rh_THJ4: 0.444207, rh_THJ3: 0.20944, rh_THJ2: 0.013805,
  rh_THJ1: 1.5708}
contacts:
- link: rh_mfmiddle
  point: [0.008968, -0.000759, 0.022841]
  normal: [0.996435, -0.084362, 0.0]
- link: rh_ffdistal
  point: [0.001, -0.004767, 0.027183]
  normal: [9.0e-06, -0.959028, 0.283311]
- link: rh_thdistal
  point: [0.007157, -0.001563, 0.030773]
  normal: [0.688232, -0.452156, 0.567355]
n_evo: 0
notes: a virtual 1 cm-radius, 3 cm-long peg pressed by the thumb pad on the radial side of the middle finger's middle
  phalanx, the index pad on top
