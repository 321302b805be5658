# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 31_ring
joint_units: rad
joints: {rh_FFJ4: 0.002392, rh_FFJ3: 1.015141, rh_FFJ2: 1.103775, rh_FFJ1: 1.103775, rh_MFJ4: 0.0, rh_MFJ3: 1.007861,
  rh_MFJ2: 0.0, rh_MFJ1: 0.0, rh_RFJ4: 0.0, rh_RFJ3: 1.5, rh_RFJ2: 1.25, rh_RFJ1: 1.25, rh_LFJ5: 0.0, rh_LFJ4: 0.0,
  rh_LFJ3: 1.5, rh_LFJ2: 1.25, rh_LFJ1: 1.25, rh_THJ5: 0.131323, rh_THJ4: 0.59735, rh_THJ3: 0.20944, rh_THJ2: -0.221458,
  rh_THJ1: 0.633135}
contacts:
- link: rh_ffproximal
  point: [-1.6e-05, -0.009, 0.021911]
  normal: [-0.001824, -0.999998, 0.0]
- link: rh_ffmiddle
  point: [-1.7e-05, -0.009, 0.012263]
  normal: [-0.001874, -0.999998, 0.0]
- link: rh_ffdistal
  point: [0.000196, -0.006536, 0.019604]
  normal: [-2.4e-05, -0.987219, 0.159371]
- link: rh_mfproximal
  point: [0.0, -0.009, 0.019591]
  normal: [0.0, -1.0, 0.0]
- link: rh_thdistal
  point: [-0.009049, -0.005808, 0.010153]
  normal: [-0.745375, -0.565757, -0.352613]
- link: rh_thmiddle
  point: [-0.007403, 0.005118, 0.016911]
  normal: [-0.822569, 0.568665, 0.0]
- link: rh_palm
  point: [0.0, -0.012, 0.085]
  normal: [0.0, -1.0, 0.0]
n_evo: 0
notes: index and thumb ringed round a virtual 2 cm-radius bar against the palm, middle proximal phalanx beside
