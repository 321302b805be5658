# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 14_tripod
joint_units: rad
joints: {rh_FFJ4: -0.349066, rh_FFJ3: 0.182128, rh_FFJ2: 1.081437, rh_FFJ1: 1.081437, rh_MFJ4: 0.29276, rh_MFJ3: 0.628229,
  rh_MFJ2: 0.802219, rh_MFJ1: 0.802219, rh_RFJ4: 0.0, rh_RFJ3: 1.4, rh_RFJ2: 1.2, rh_RFJ1: 1.2, rh_LFJ5: 0.0, rh_LFJ4: 0.0,
  rh_LFJ3: 1.4, rh_LFJ2: 1.2, rh_LFJ1: 1.2, rh_THJ5: 0.817887, rh_THJ4: 0.906905, rh_THJ3: -0.20944, rh_THJ2: -0.306142,
  rh_THJ1: 0.038338}
contacts:
- link: rh_ffdistal
  point: [-0.003216, 0.001509, 0.031706]
  normal: [-0.327032, 0.058565, 0.943197]
- link: rh_mfdistal
  point: [0.006088, -0.001837, 0.027644]
  normal: [0.831533, -0.485174, 0.270479]
- link: rh_thdistal
  point: [0.007838, -0.003963, 0.025153]
  normal: [0.729173, -0.638398, 0.246486]
n_evo: 0
notes: index, middle and thumb pads on a virtual 2 cm-radius ball
