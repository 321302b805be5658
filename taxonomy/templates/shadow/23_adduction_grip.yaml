# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 23_adduction_grip
joint_units: rad
joints: {rh_FFJ4: -0.028324, rh_FFJ3: 0.03499, rh_FFJ2: 0.146828, rh_FFJ1: 0.146828, rh_MFJ4: 0.02502, rh_MFJ3: -0.062276,
  rh_MFJ2: 0.382086, rh_MFJ1: 0.382086, rh_RFJ4: 0.0, rh_RFJ3: 1.4, rh_RFJ2: 1.2, rh_RFJ1: 1.2, rh_LFJ5: 0.0, rh_LFJ4: 0.0,
  rh_LFJ3: 1.4, rh_LFJ2: 1.2, rh_LFJ1: 1.2, rh_THJ5: 0.0, rh_THJ4: 0.0, rh_THJ3: 0.0, rh_THJ2: 0.0, rh_THJ1: 0.0}
contacts:
- link: rh_ffmiddle
  point: [-0.008936, 0.00107, 0.024816]
  normal: [-0.992906, 0.118904, 0.0]
- link: rh_ffdistal
  point: [-0.008291, -0.003644, 0.007078]
  normal: [-0.758305, -0.325417, -0.564869]
- link: rh_mfmiddle
  point: [0.008886, 0.001429, 0.021228]
  normal: [0.987319, 0.158748, 0.0]
- link: rh_mfdistal
  point: [0.007518, -0.005017, 0.007078]
  normal: [0.632294, -0.490456, -0.599715]
n_evo: 0
notes: a virtual 6 mm-radius stick (a cigarette) between the sides of the index and middle fingers
