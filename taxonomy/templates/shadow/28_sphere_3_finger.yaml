# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 28_sphere_3_finger
joint_units: rad
joints: {rh_FFJ4: 0.027374, rh_FFJ3: 0.966468, rh_FFJ2: 0.796417, rh_FFJ1: 0.725529, rh_MFJ4: 0.005491, rh_MFJ3: 0.926504,
  rh_MFJ2: 0.893209, rh_MFJ1: 0.487311, rh_RFJ4: 0.086544, rh_RFJ3: 0.97929, rh_RFJ2: 0.770621, rh_RFJ1: 0.806877,
  rh_LFJ5: 0.0, rh_LFJ4: 0.0, rh_LFJ3: 1.5, rh_LFJ2: 1.5, rh_LFJ1: 1.0, rh_THJ5: 0.586004, rh_THJ4: 0.698466, rh_THJ3: 0.201154,
  rh_THJ2: -0.646001, rh_THJ1: 1.52079}
contacts:
- link: rh_ffproximal
  point: [-0.004467, -0.007813, 0.028836]
  normal: [-0.496335, -0.868131, 0.0]
- link: rh_ffmiddle
  point: [-0.00444, -0.007828, 0.015458]
  normal: [-0.493383, -0.869812, 0.0]
- link: rh_ffdistal
  point: [-0.005363, -0.006498, 0.014515]
  normal: [-0.46956, -0.876858, 0.103124]
- link: rh_mfproximal
  point: [0.000191, -0.008998, 0.024563]
  normal: [0.021208, -0.999775, 0.0]
- link: rh_mfmiddle
  point: [0.00019, -0.008998, 0.020084]
  normal: [0.021123, -0.999777, 0.0]
- link: rh_mfdistal
  point: [0.000894, -0.007239, 0.013269]
  normal: [0.0, -0.99835, 0.057419]
- link: rh_rfproximal
  point: [0.005037, -0.007458, 0.03013]
  normal: [0.559689, -0.828703, 0.0]
- link: rh_rfmiddle
  point: [0.005015, -0.007473, 0.014302]
  normal: [0.557227, -0.83036, 0.0]
- link: rh_rfdistal
  point: [0.005691, -0.006207, 0.014962]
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
