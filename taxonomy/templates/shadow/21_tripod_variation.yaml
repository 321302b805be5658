# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 21_tripod_variation
joint_units: rad
joints: {rh_FFJ4: 0.172095, rh_FFJ3: 0.195981, rh_FFJ2: 1.5708, rh_FFJ1: 0.204452, rh_MFJ4: 0.13087, rh_MFJ3: 0.334431,
  rh_MFJ2: 1.5708, rh_MFJ1: 0.025227, rh_RFJ4: -0.035138, rh_RFJ3: 0.447717, rh_RFJ2: 1.348926, rh_RFJ1: 0.0, rh_LFJ5: 0.0,
  rh_LFJ4: 0.0, rh_LFJ3: 1.4, rh_LFJ2: 1.4, rh_LFJ1: 1.0, rh_THJ5: 0.911125, rh_THJ4: 1.22173, rh_THJ3: -0.118905,
  rh_THJ2: -0.023477, rh_THJ1: -0.110341}
contacts:
- link: rh_ffdistal
  point: [0.000882, -0.00408, 0.028991]
  normal: [5.0e-06, -0.868445, 0.495786]
- link: rh_mfdistal
  point: [0.001283, -0.003999, 0.029134]
  normal: [5.0e-06, -0.868445, 0.495786]
- link: rh_rfdistal
  point: [0.001523, -0.00446, 0.028133]
  normal: [0.077895, -0.925441, 0.370799]
- link: rh_thdistal
  point: [-0.0046, -0.003991, 0.030626]
  normal: [-0.350888, -0.756012, 0.55256]
n_evo: 0
notes: a virtual chopstick (5 mm radius) on the index, middle and ring pads against the thumb pad; no palm contact
