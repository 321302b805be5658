# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 26_sphere_4_finger
joint_units: rad
joints: {rh_FFJ4: -0.15476, rh_FFJ3: 0.961491, rh_FFJ2: 0.680002, rh_FFJ1: 0.680002, rh_MFJ4: -0.264006, rh_MFJ3: 0.848108,
  rh_MFJ2: 0.594019, rh_MFJ1: 0.594019, rh_RFJ4: -0.340529, rh_RFJ3: 0.799412, rh_RFJ2: 0.580877, rh_RFJ1: 0.580877,
  rh_LFJ5: 0.0, rh_LFJ4: -0.349066, rh_LFJ3: 0.933386, rh_LFJ2: 0.667046, rh_LFJ1: 0.667046, rh_THJ5: 0.662744,
  rh_THJ4: 0.935009, rh_THJ3: -0.188264, rh_THJ2: -0.698132, rh_THJ1: 1.467101}
contacts:
- link: rh_ffproximal
  point: [-0.005349, -0.007238, 0.034077]
  normal: [-0.594343, -0.804212, 0.0]
- link: rh_ffmiddle
  point: [-0.005559, -0.007078, 0.017937]
  normal: [-0.617665, -0.786441, 0.0]
- link: rh_ffdistal
  point: [-0.006143, -0.005896, 0.015194]
  normal: [-0.621118, -0.776284, 0.10768]
- link: rh_mfproximal
  point: [-0.001328, -0.008901, 0.028164]
  normal: [-0.147578, -0.98905, 0.0]
- link: rh_mfmiddle
  point: [-0.00129, -0.008907, 0.012176]
  normal: [-0.143294, -0.98968, 0.0]
- link: rh_mfdistal
  point: [-0.003611, -0.007167, 0.013552]
  normal: [-0.144496, -0.986887, 0.071937]
- link: rh_rfproximal
  point: [0.00137, -0.008895, 0.028149]
  normal: [0.152197, -0.98835, 0.0]
- link: rh_rfmiddle
  point: [0.00132, -0.008903, 0.01096]
  normal: [0.146667, -0.989186, 0.0]
- link: rh_rfdistal
  point: [0.003637, -0.007228, 0.012376]
  normal: [0.142642, -0.988401, 0.052113]
- link: rh_lfproximal
  point: [0.005359, -0.007231, 0.034234]
  normal: [0.595428, -0.803408, 0.0]
- link: rh_lfmiddle
  point: [0.005545, -0.007089, 0.016999]
  normal: [0.616096, -0.787671, 0.0]
- link: rh_lfdistal
  point: [0.006167, -0.005979, 0.014126]
  normal: [0.621688, -0.776616, 0.10184]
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
