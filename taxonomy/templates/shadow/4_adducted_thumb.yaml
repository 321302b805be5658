# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 4_adducted_thumb
joint_units: rad
joints: {rh_FFJ4: 0.009888, rh_FFJ3: 1.105313, rh_FFJ2: 0.962359, rh_FFJ1: 0.844488, rh_MFJ4: 0.015938, rh_MFJ3: 1.239728,
  rh_MFJ2: 0.696994, rh_MFJ1: 1.18695, rh_RFJ4: -0.009888, rh_RFJ3: 1.105313, rh_RFJ2: 0.962359, rh_RFJ1: 0.844488,
  rh_LFJ5: 0.0, rh_LFJ4: 0.001825, rh_LFJ3: 0.937288, rh_LFJ2: 1.110293, rh_LFJ1: 0.585564, rh_THJ5: -0.354504,
  rh_THJ4: 1.093886, rh_THJ3: 0.20944, rh_THJ2: 0.558373, rh_THJ1: 1.5708}
contacts:
- link: rh_ffproximal
  point: [-7.4e-05, -0.009, 0.024087]
  normal: [-0.008269, -0.999966, 0.0]
- link: rh_ffdistal
  point: [4.9e-05, -0.006734, 0.018262]
  normal: [0.000159, -0.989426, 0.145041]
- link: rh_mfproximal
  point: [-0.000126, -0.008999, 0.027191]
  normal: [-0.013988, -0.999902, 0.0]
- link: rh_mfdistal
  point: [-1.2e-05, -0.005698, 0.023765]
  normal: [2.0e-06, -0.972716, 0.231999]
- link: rh_rfproximal
  point: [-7.4e-05, -0.009, 0.024087]
  normal: [-0.008269, -0.999966, 0.0]
- link: rh_rfdistal
  point: [4.9e-05, -0.006734, 0.018262]
  normal: [0.000159, -0.989426, 0.145041]
- link: rh_lfproximal
  point: [1.2e-05, -0.009, 0.023013]
  normal: [0.001367, -0.999999, 0.0]
- link: rh_lfdistal
  point: [0.000231, -0.007295, 0.011865]
  normal: [2.7e-05, -0.999213, 0.039669]
- link: rh_lfmetacarpal
  point: [-0.0, -0.012, 0.05429]
  normal: [0.0, -1.0, 0.0]
- link: rh_thdistal
  point: [-0.006156, -0.003655, 0.0297]
  normal: [-0.539454, -0.714383, 0.445697]
- link: rh_palm
  point: [0.0, -0.012, 0.075]
  normal: [0.0, -1.0, 0.0]
n_evo: 0
notes: palm and fingers round a virtual 2.5 cm-radius bar, the adducted thumb pad on its far side
