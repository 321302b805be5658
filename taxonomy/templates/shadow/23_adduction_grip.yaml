# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 23_adduction_grip
joint_units: rad
joints: {rh_FFJ4: -0.037084, rh_FFJ3: 0.028068, rh_FFJ2: 0.09201, rh_FFJ1: 0.447038, rh_MFJ4: 0.038582, rh_MFJ3: 0.019451,
  rh_MFJ2: 0.018489, rh_MFJ1: 1.053226, rh_RFJ4: 0.0, rh_RFJ3: 1.4, rh_RFJ2: 1.4, rh_RFJ1: 1.0, rh_LFJ5: 0.0, rh_LFJ4: 0.0,
  rh_LFJ3: 1.4, rh_LFJ2: 1.4, rh_LFJ1: 1.0, rh_THJ5: 0.0, rh_THJ4: 0.0, rh_THJ3: 0.0, rh_THJ2: 0.0, rh_THJ1: 0.0}
contacts:
- link: rh_ffmiddle
  point: [-0.008977, 0.000638, 0.024623]
  normal: [-0.997482, 0.070926, 0.0]
- link: rh_ffdistal
  point: [-0.008169, -0.003905, 0.007078]
  normal: [-0.735954, -0.345007, -0.58253]
- link: rh_mfmiddle
  point: [0.008999, 0.000135, 0.020542]
  normal: [0.999887, 0.015005, 0.0]
- link: rh_mfdistal
  point: [0.008074, -0.004034, 0.007078]
  normal: [0.724583, -0.377009, -0.576926]
n_evo: 0
notes: a virtual 6 mm-radius stick (a cigarette) between the sides of the index and middle fingers
