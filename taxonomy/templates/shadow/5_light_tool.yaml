# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 5_light_tool
joint_units: rad
joints: {rh_FFJ4: 0.002495, rh_FFJ3: 1.403254, rh_FFJ2: 1.215146, rh_FFJ1: 1.121979, rh_MFJ4: 0.001901, rh_MFJ3: 1.538767,
  rh_MFJ2: 1.02116, rh_MFJ1: 1.312819, rh_RFJ4: -0.002495, rh_RFJ3: 1.403254, rh_RFJ2: 1.215146, rh_RFJ1: 1.121979,
  rh_LFJ5: 0.0, rh_LFJ4: -0.001855, rh_LFJ3: 1.188638, rh_LFJ2: 1.407906, rh_LFJ1: 0.988874, rh_THJ5: -0.946522,
  rh_THJ4: 0.514947, rh_THJ3: 0.20944, rh_THJ2: 0.698132, rh_THJ1: 1.46324}
contacts:
- link: rh_ffproximal
  point: [-1.9e-05, -0.009, 0.024273]
  normal: [-0.002126, -0.999998, 0.0]
- link: rh_ffmiddle
  point: [-1.1e-05, -0.009, 0.015646]
  normal: [-0.001203, -0.999999, 0.0]
- link: rh_ffdistal
  point: [0.000241, -0.006618, 0.019048]
  normal: [-0.00013, -0.989328, 0.145704]
- link: rh_mfproximal
  point: [-1.5e-05, -0.009, 0.027217]
  normal: [-0.001655, -0.999999, 0.0]
- link: rh_mfmiddle
  point: [-8.0e-06, -0.009, 0.01193]
  normal: [-0.000924, -1.0, 0.0]
- link: rh_mfdistal
  point: [0.000229, -0.006238, 0.021262]
  normal: [-4.0e-05, -0.981707, 0.190396]
- link: rh_rfproximal
  point: [-1.9e-05, -0.009, 0.024273]
  normal: [-0.002126, -0.999998, 0.0]
- link: rh_rfmiddle
  point: [-1.1e-05, -0.009, 0.015646]
  normal: [-0.001203, -0.999999, 0.0]
- link: rh_rfdistal
  point: [0.000241, -0.006618, 0.019048]
  normal: [-0.00013, -0.989328, 0.145704]
- link: rh_lfproximal
  point: [-1.3e-05, -0.009, 0.021692]
  normal: [-0.001461, -0.999999, 0.0]
- link: rh_lfmiddle
  point: [-8.0e-06, -0.009, 0.017053]
  normal: [-0.000937, -1.0, 0.0]
- link: rh_lfdistal
  point: [0.000228, -0.006993, 0.016216]
  normal: [7.0e-06, -0.994507, 0.104671]
- link: rh_thdistal
  point: [-0.009767, -0.004777, 0.010536]
  normal: [-0.890404, -0.453596, -0.037838]
- link: rh_palm
  point: [0.0, -0.012, 0.075]
  normal: [0.0, -1.0, 0.0]
n_evo: 0
notes: palm and the four fingers round a virtual 1.5 cm-radius handle, the adducted thumb pad on it beyond the index
