# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 21_tripod_variation
joint_units: rad
joints: {rh_FFJ4: 0.169104, rh_FFJ3: 0.303751, rh_FFJ2: 1.036409, rh_FFJ1: 1.036409, rh_MFJ4: 0.127306, rh_MFJ3: 0.445734,
  rh_MFJ2: 0.968705, rh_MFJ1: 0.968705, rh_RFJ4: -0.051893, rh_RFJ3: 0.527611, rh_RFJ2: 0.8294, rh_RFJ1: 0.8294,
  rh_LFJ5: 0.0, rh_LFJ4: 0.0, rh_LFJ3: 1.4, rh_LFJ2: 1.2, rh_LFJ1: 1.2, rh_THJ5: 0.911125, rh_THJ4: 1.22173, rh_THJ3: -0.118905,
  rh_THJ2: -0.023477, rh_THJ1: -0.110341}
contacts:
- link: rh_ffdistal
  point: [0.00111, -0.002036, 0.031155]
  normal: [3.0e-05, -0.546812, 0.837256]
- link: rh_mfdistal
  point: [0.001376, -0.002062, 0.031137]
  normal: [0.026293, -0.546409, 0.837105]
- link: rh_rfdistal
  point: [0.0017, -0.002909, 0.030462]
  normal: [0.061553, -0.699043, 0.712425]
- link: rh_thdistal
  point: [-0.0046, -0.003991, 0.030626]
  normal: [-0.350888, -0.756012, 0.55256]
n_evo: 0
notes: a virtual chopstick (5 mm radius) on the index, middle and ring pads against the thumb pad; no palm contact
