# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 9_palmar_pinch
joint_units: rad
joints: {rh_FFJ4: 0.349066, rh_FFJ3: 0.64644, rh_FFJ2: 0.774265, rh_FFJ1: 0.774265, rh_MFJ4: 0.0, rh_MFJ3: 1.4,
  rh_MFJ2: 1.2, rh_MFJ1: 1.2, rh_RFJ4: 0.0, rh_RFJ3: 1.4, rh_RFJ2: 1.2, rh_RFJ1: 1.2, rh_LFJ5: 0.0, rh_LFJ4: 0.0,
  rh_LFJ3: 1.4, rh_LFJ2: 1.2, rh_LFJ1: 1.2, rh_THJ5: 0.831202, rh_THJ4: 0.811107, rh_THJ3: -0.20944, rh_THJ2: -0.368393,
  rh_THJ1: 0.051814}
contacts:
- link: rh_ffdistal
  point: [0.006421, -0.003845, 0.022045]
  normal: [0.792496, -0.570667, 0.215151]
- link: rh_thdistal
  point: [0.00686, -0.004715, 0.025804]
  normal: [0.653539, -0.710282, 0.261507]
n_evo: 0
notes: index and thumb pads on a virtual 1.5 cm-radius ball
