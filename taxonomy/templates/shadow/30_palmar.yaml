# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 30_palmar
joint_units: rad
joints: {rh_FFJ4: 7.0e-06, rh_FFJ3: 0.062469, rh_FFJ2: 0.0, rh_FFJ1: 0.004672, rh_MFJ4: 7.0e-06, rh_MFJ3: 0.062469,
  rh_MFJ2: 0.0, rh_MFJ1: 0.004672, rh_RFJ4: -7.0e-06, rh_RFJ3: 0.062469, rh_RFJ2: 0.0, rh_RFJ1: 0.004672, rh_LFJ5: 0.079063,
  rh_LFJ4: -0.006076, rh_LFJ3: -0.047954, rh_LFJ2: 0.017597, rh_LFJ1: 0.104413, rh_THJ5: 0.0, rh_THJ4: 0.0, rh_THJ3: 0.0,
  rh_THJ2: 0.0, rh_THJ1: 0.0}
contacts:
- link: rh_ffproximal
  point: [-0.0, -0.009, 0.025805]
  normal: [0.0, -1.0, 0.0]
- link: rh_ffmiddle
  point: [0.0, -0.009, 0.013051]
  normal: [0.0, -1.0, 0.0]
- link: rh_ffdistal
  point: [0.00021, -0.006319, 0.020821]
  normal: [-0.002044, -0.983558, 0.180578]
- link: rh_mfproximal
  point: [0.0, -0.009, 0.025805]
  normal: [0.0, -1.0, 0.0]
- link: rh_mfmiddle
  point: [0.0, -0.009, 0.013051]
  normal: [0.0, -1.0, 0.0]
- link: rh_mfdistal
  point: [0.00021, -0.006319, 0.020821]
  normal: [-0.002044, -0.983558, 0.180578]
- link: rh_rfproximal
  point: [0.0, -0.009, 0.025805]
  normal: [0.0, -1.0, 0.0]
- link: rh_rfmiddle
  point: [0.0, -0.009, 0.013051]
  normal: [0.0, -1.0, 0.0]
- link: rh_rfdistal
  point: [0.00021, -0.006319, 0.020821]
  normal: [-0.002044, -0.983558, 0.180578]
- link: rh_lfproximal
  point: [-0.000343, -0.008993, 0.024978]
  normal: [-0.038164, -0.999271, 0.0]
- link: rh_lfmiddle
  point: [-0.000338, -0.008994, 0.012652]
  normal: [-0.037597, -0.999293, 0.0]
- link: rh_lfdistal
  point: [-0.000441, -0.006222, 0.021339]
  normal: [-0.002044, -0.983558, 0.180578]
- link: rh_palm
  point: [0.0, -0.012, 0.0]
  normal: [0.0, -1.0, 0.0]
n_evo: 0
notes: a virtual 1 cm board (9 cm square) on the flat palm and fingers, carried palm up (gravity-like wrenches,
  no force closure); the thumb stays beside it (under a board it would dip into it)
