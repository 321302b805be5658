# Authored by tools/author_templates.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 1_large_diameter
joint_units: rad
joints: {rh_FFJ4: -0.004077, rh_FFJ3: 1.443251, rh_FFJ2: 0.128302, rh_FFJ1: 0.607012, rh_MFJ4: -0.002045, rh_MFJ3: 1.547876,
  rh_MFJ2: 0.0, rh_MFJ1: 0.639043, rh_RFJ4: 0.004077, rh_RFJ3: 1.443251, rh_RFJ2: 0.128302, rh_RFJ1: 0.607012, rh_LFJ5: 0.0,
  rh_LFJ4: 0.01243, rh_LFJ3: 1.238578, rh_LFJ2: 0.359161, rh_LFJ1: 0.515261, rh_THJ5: -0.383759, rh_THJ4: 1.210917,
  rh_THJ3: -0.20944, rh_THJ2: -0.218644, rh_THJ1: 1.02845}
contacts:
- link: rh_ffproximal
  point: [3.1e-05, -0.008988, 0.045462]
  normal: [0.003448, -0.998674, 0.051364]
- link: rh_ffmiddle
  point: [3.2e-05, -0.009, 0.007396]
  normal: [0.003504, -0.999994, 0.0]
- link: rh_ffdistal
  point: [0.000343, -0.007338, 0.008773]
  normal: [0.0, -1.0, -0.00017]
- link: rh_mfproximal
  point: [1.8e-05, -0.008898, 0.046349]
  normal: [0.001962, -0.988697, 0.149912]
- link: rh_mfmiddle
  point: [1.8e-05, -0.009, 0.006093]
  normal: [0.001985, -0.999998, 0.0]
- link: rh_mfdistal
  point: [0.00028, -0.007338, 0.008795]
  normal: [0.0, -1.0, -0.00017]
- link: rh_rfproximal
  point: [3.1e-05, -0.008988, 0.045462]
  normal: [0.003448, -0.998674, 0.051364]
- link: rh_rfmiddle
  point: [3.2e-05, -0.009, 0.007396]
  normal: [0.003504, -0.999994, 0.0]
- link: rh_rfdistal
  point: [0.000343, -0.007338, 0.008773]
  normal: [0.0, -1.0, -0.00017]
- link: rh_lfproximal
  point: [7.1e-05, -0.009, 0.040515]
  normal: [0.00784, -0.999969, 0.0]
- link: rh_lfmiddle
  point: [7.2e-05, -0.009, 0.010566]
  normal: [0.008052, -0.999968, 0.0]
- link: rh_lfdistal
  point: [0.000529, -0.007338, 0.007601]
  normal: [0.0, -1.0, -0.00017]
- link: rh_thmiddle
  point: [-0.007111, 0.005517, 0.00999]
  normal: [-0.790086, 0.612997, 0.0]
- link: rh_thdistal
  point: [-0.009041, -0.005923, 0.010535]
  normal: [-0.765876, -0.642529, -0.024302]
- link: rh_palm
  point: [0.0037, -0.012, 0.06]
  normal: [0.0, -1.0, 0.0]
n_evo: 0
notes: palm, every phalanx of the four fingers and the thumb wrapped round a virtual cylinder of radius 4 cm
