# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 26_sphere_4_finger
joint_units: rad
joints: {rh_FFJ4: -0.155589, rh_FFJ3: 0.963941, rh_FFJ2: 0.6618, rh_FFJ1: 0.706421, rh_MFJ4: -0.267951, rh_MFJ3: 0.806637,
  rh_MFJ2: 0.739992, rh_MFJ1: 0.34487, rh_RFJ4: -0.343266, rh_RFJ3: 0.760784, rh_RFJ2: 0.710027, rh_RFJ1: 0.356291,
  rh_LFJ5: 0.0, rh_LFJ4: -0.349066, rh_LFJ3: 0.912912, rh_LFJ2: 0.734556, rh_LFJ1: 0.560115, rh_THJ5: 0.662744,
  rh_THJ4: 0.935009, rh_THJ3: -0.188264, rh_THJ2: -0.698132, rh_THJ1: 1.467101}
contacts:
- link: rh_ffproximal
  point: [-0.005353, -0.007235, 0.034165]
  normal: [-0.59476, -0.803903, 0.0]
- link: rh_ffmiddle
  point: [-0.005539, -0.007094, 0.017245]
  normal: [-0.615427, -0.788194, 0.0]
- link: rh_ffdistal
  point: [-0.006135, -0.005888, 0.015293]
  normal: [-0.619955, -0.775442, 0.119777]
- link: rh_mfproximal
  point: [-0.001285, -0.008908, 0.026186]
  normal: [-0.142801, -0.989751, 0.0]
- link: rh_mfmiddle
  point: [-0.001281, -0.008908, 0.018357]
  normal: [-0.142284, -0.989826, 0.0]
- link: rh_mfdistal
  point: [-0.003879, -0.00728, 0.009581]
  normal: [-0.08393, -0.996439, 0.008037]
- link: rh_rfproximal
  point: [0.001333, -0.008901, 0.026352]
  normal: [0.148057, -0.988979, 0.0]
- link: rh_rfmiddle
  point: [0.001309, -0.008904, 0.016305]
  normal: [0.145412, -0.989371, 0.0]
- link: rh_rfdistal
  point: [0.003731, -0.007292, 0.008446]
  normal: [0.100751, -0.994912, 0.0]
- link: rh_lfproximal
  point: [0.005301, -0.007273, 0.033384]
  normal: [0.589014, -0.808123, 0.0]
- link: rh_lfmiddle
  point: [0.005558, -0.007078, 0.019424]
  normal: [0.617592, -0.786499, 0.0]
- link: rh_lfdistal
  point: [0.006289, -0.006066, 0.012519]
  normal: [0.623817, -0.777757, 0.077114]
- link: rh_thdistal
  point: [0.00769, -0.005239, 0.022002]
  normal: [0.697398, -0.685634, 0.208668]
- link: rh_thmiddle
  point: [-0.0061, -0.006617, 0.003261]
  normal: [-0.677783, -0.735262, 0.0]
- link: rh_palm
  point: [0.0, -0.012, 0.085]
  normal: [0.0, -1.0, 0.0]
n_evo: 0
notes: palm, the four fingers and the thumb round a virtual 4 cm-radius ball
