# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 3_medium_wrap
joint_units: rad
joints: {rh_FFJ4: 0.000573, rh_FFJ3: 1.056012, rh_FFJ2: 0.776351, rh_FFJ1: 0.776351, rh_MFJ4: 0.010877, rh_MFJ3: 1.115923,
  rh_MFJ2: 0.776317, rh_MFJ1: 0.776317, rh_RFJ4: -0.000573, rh_RFJ3: 1.056012, rh_RFJ2: 0.776351, rh_RFJ1: 0.776351,
  rh_LFJ5: 0.006558, rh_LFJ4: -0.006682, rh_LFJ3: 0.930318, rh_LFJ2: 0.761104, rh_LFJ1: 0.761104, rh_THJ5: -0.10342,
  rh_THJ4: 1.14219, rh_THJ3: 0.20944, rh_THJ2: -0.009039, rh_THJ1: 1.5708}
contacts:
- link: rh_ffproximal
  point: [-4.0e-06, -0.009, 0.02671]
  normal: [-0.00046, -1.0, 0.0]
- link: rh_ffmiddle
  point: [-5.0e-06, -0.009, 0.013637]
  normal: [-0.000529, -1.0, 0.0]
- link: rh_ffdistal
  point: [0.000182, -0.006931, 0.016801]
  normal: [7.0e-06, -0.994494, 0.104789]
- link: rh_mfproximal
  point: [-8.3e-05, -0.009, 0.027186]
  normal: [-0.009222, -0.999957, 0.0]
- link: rh_mfmiddle
  point: [-8.9e-05, -0.009, 0.015323]
  normal: [-0.009884, -0.999951, 0.0]
- link: rh_mfdistal
  point: [-0.000143, -0.006837, 0.017561]
  normal: [0.000159, -0.989426, 0.145041]
- link: rh_rfproximal
  point: [-4.0e-06, -0.009, 0.02671]
  normal: [-0.00046, -1.0, 0.0]
- link: rh_rfmiddle
  point: [-5.0e-06, -0.009, 0.013637]
  normal: [-0.000529, -1.0, 0.0]
- link: rh_rfdistal
  point: [0.000182, -0.006931, 0.016801]
  normal: [7.0e-06, -0.994494, 0.104789]
- link: rh_lfproximal
  point: [-7.2e-05, -0.009, 0.026735]
  normal: [-0.007971, -0.999968, 0.0]
- link: rh_lfmiddle
  point: [-5.0e-05, -0.009, 0.010273]
  normal: [-0.005553, -0.999985, 0.0]
- link: rh_lfdistal
  point: [0.000238, -0.007239, 0.013272]
  normal: [0.0, -0.99835, 0.057419]
- link: rh_thdistal
  point: [-0.005614, -0.005991, 0.024558]
  normal: [-0.443225, -0.855501, 0.267711]
- link: rh_palm
  point: [0.0, -0.012, 0.075]
  normal: [0.0, -1.0, 0.0]
n_evo: 0
notes: palm, the four fingers and the thumb tip wrapped round a virtual 3 cm-radius bar (10 cm long)
