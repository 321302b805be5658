# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 28_sphere_3_finger
joint_units: rad
joints: {rh_FFJ4: 0.027287, rh_FFJ3: 0.972971, rh_FFJ2: 0.769898, rh_FFJ1: 0.769898, rh_MFJ4: 0.004774, rh_MFJ3: 0.964037,
  rh_MFJ2: 0.740589, rh_MFJ1: 0.740589, rh_RFJ4: 0.087014, rh_RFJ3: 0.975764, rh_RFJ2: 0.784959, rh_RFJ1: 0.784959,
  rh_LFJ5: 0.0, rh_LFJ4: 0.0, rh_LFJ3: 1.5, rh_LFJ2: 1.25, rh_LFJ1: 1.25, rh_THJ5: 0.586004, rh_THJ4: 0.698466,
  rh_THJ3: 0.201154, rh_THJ2: -0.646001, rh_THJ1: 1.52079}
contacts:
- link: rh_ffproximal
  point: [-0.004484, -0.007804, 0.029078]
  normal: [-0.498185, -0.867071, 0.0]
- link: rh_ffmiddle
  point: [-0.004432, -0.007833, 0.014496]
  normal: [-0.492431, -0.870352, 0.0]
- link: rh_ffdistal
  point: [-0.005301, -0.006441, 0.015273]
  normal: [-0.468295, -0.875899, 0.116194]
- link: rh_mfproximal
  point: [0.000198, -0.008998, 0.026131]
  normal: [0.022026, -0.999757, 0.0]
- link: rh_mfmiddle
  point: [0.000189, -0.008998, 0.01392]
  normal: [0.021047, -0.999778, 0.0]
- link: rh_mfdistal
  point: [0.000909, -0.006909, 0.01698]
  normal: [7.0e-06, -0.992539, 0.121924]
- link: rh_rfproximal
  point: [0.005029, -0.007464, 0.03001]
  normal: [0.558751, -0.829335, 0.0]
- link: rh_rfmiddle
  point: [0.005021, -0.007469, 0.014801]
  normal: [0.557915, -0.829898, 0.0]
- link: rh_rfdistal
  point: [0.005724, -0.00624, 0.014559]
  normal: [0.547243, -0.829329, 0.112866]
- link: rh_thdistal
  point: [0.007101, -0.005733, 0.02215]
  normal: [0.6181, -0.750367, 0.234312]
- link: rh_thmiddle
  point: [-0.006689, -0.006021, 0.003512]
  normal: [-0.743239, -0.669026, 0.0]
- link: rh_palm
  point: [0.013841, -0.012, 0.085379]
  normal: [0.0, -1.0, 0.0]
n_evo: 0
notes: palm, index, middle, ring and thumb round a virtual 3.3 cm-radius ball; little finger folded
