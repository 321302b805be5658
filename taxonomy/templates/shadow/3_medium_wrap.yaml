# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 3_medium_wrap
joint_units: rad
joints: {rh_FFJ4: 0.000661, rh_FFJ3: 1.008511, rh_FFJ2: 0.958971, rh_FFJ1: 0.461431, rh_MFJ4: 0.010355, rh_MFJ3: 1.095598,
  rh_MFJ2: 0.855483, rh_MFJ1: 0.652729, rh_RFJ4: -0.000661, rh_RFJ3: 1.008511, rh_RFJ2: 0.958971, rh_RFJ1: 0.461431,
  rh_LFJ5: 0.033951, rh_LFJ4: -0.041853, rh_LFJ3: 0.849246, rh_LFJ2: 0.976726, rh_LFJ1: 0.420898, rh_THJ5: -0.10342,
  rh_THJ4: 1.14219, rh_THJ3: 0.20944, rh_THJ2: -0.009039, rh_THJ1: 1.5708}
contacts:
- link: rh_ffproximal
  point: [-5.0e-06, -0.009, 0.024871]
  normal: [-0.000533, -1.0, 0.0]
- link: rh_ffmiddle
  point: [-5.0e-06, -0.009, 0.02062]
  normal: [-0.000597, -1.0, 0.0]
- link: rh_ffdistal
  point: [0.000176, -0.007278, 0.01229]
  normal: [2.7e-05, -0.999213, 0.039669]
- link: rh_mfproximal
  point: [-7.8e-05, -0.009, 0.026367]
  normal: [-0.008718, -0.999962, 0.0]
- link: rh_mfmiddle
  point: [-8.3e-05, -0.009, 0.018394]
  normal: [-0.009258, -0.999957, 0.0]
- link: rh_mfdistal
  point: [-0.000121, -0.006977, 0.016363]
  normal: [7.0e-06, -0.994507, 0.104671]
- link: rh_rfproximal
  point: [-5.0e-06, -0.009, 0.024871]
  normal: [-0.000533, -1.0, 0.0]
- link: rh_rfmiddle
  point: [-5.0e-06, -0.009, 0.02062]
  normal: [-0.000597, -1.0, 0.0]
- link: rh_rfdistal
  point: [0.000176, -0.007278, 0.01229]
  normal: [2.7e-05, -0.999213, 0.039669]
- link: rh_lfproximal
  point: [-0.000417, -0.00899, 0.023696]
  normal: [-0.046368, -0.998924, 0.0]
- link: rh_lfmiddle
  point: [-0.000291, -0.008995, 0.017105]
  normal: [-0.03238, -0.999476, 0.0]
- link: rh_lfdistal
  point: [-5.4e-05, -0.007338, 0.00808]
  normal: [0.0, -1.0, -0.00017]
- link: rh_thdistal
  point: [-0.005614, -0.005991, 0.024558]
  normal: [-0.443225, -0.855501, 0.267711]
- link: rh_palm
  point: [0.0, -0.012, 0.075]
  normal: [0.0, -1.0, 0.0]
n_evo: 0
notes: palm, the four fingers and the thumb tip wrapped round a virtual 3 cm-radius bar (10 cm long)
