# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 17_index_finger_extension
joint_units: rad
joints: {rh_FFJ4: -0.001682, rh_FFJ3: 0.774165, rh_FFJ2: 1.5708, rh_FFJ1: 0.759557, rh_MFJ4: 0.00299, rh_MFJ3: 1.494198,
  rh_MFJ2: 0.552512, rh_MFJ1: 1.5708, rh_RFJ4: -0.002267, rh_RFJ3: 1.415157, rh_RFJ2: 0.623147, rh_RFJ1: 1.5708,
  rh_LFJ5: 0.011557, rh_LFJ4: 0.026043, rh_LFJ3: 1.182882, rh_LFJ2: 0.993645, rh_LFJ1: 1.27189, rh_THJ5: -0.709848,
  rh_THJ4: 0.740024, rh_THJ3: 0.20944, rh_THJ2: 0.684604, rh_THJ1: 1.324122}
contacts:
- link: rh_mfproximal
  point: [-2.5e-05, -0.009, 0.029687]
  normal: [-0.002731, -0.999996, 0.0]
- link: rh_mfdistal
  point: [0.00012, -0.004482, 0.028112]
  normal: [0.001003, -0.93627, 0.351279]
- link: rh_rfproximal
  point: [-1.8e-05, -0.009, 0.027738]
  normal: [-0.002032, -0.999998, 0.0]
- link: rh_rfdistal
  point: [0.00023, -0.004485, 0.028103]
  normal: [0.001003, -0.93627, 0.351279]
- link: rh_lfproximal
  point: [0.000168, -0.008998, 0.023163]
  normal: [0.018706, -0.999825, 0.0]
- link: rh_lfdistal
  point: [0.000499, -0.00575, 0.023529]
  normal: [-5.4e-05, -0.976638, 0.214889]
- link: rh_ffdistal
  point: [0.000232, -0.003891, 0.029312]
  normal: [0.000241, -0.838772, 0.544483]
- link: rh_lfmetacarpal
  point: [-0.000487, -0.012, 0.049501]
  normal: [0.0, -1.0, 0.0]
- link: rh_thdistal
  point: [-0.008302, -0.006552, 0.01276]
  normal: [-0.707993, -0.701568, 0.080921]
- link: rh_palm
  point: [0.0, -0.012, 0.07]
  normal: [0.0, -1.0, 0.0]
n_evo: 0
notes: a virtual 1.8 cm-radius handle wrapped by middle, ring and little against the palm; the index, kept straight
  at its middle and distal joints, presses its pad on the handle (Shadow's index cannot lie along a handle its neighbours
  wrap, so only its distal phalanx touches)
