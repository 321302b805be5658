# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 18_extension_type
joint_units: rad
joints: {rh_FFJ4: -9.6e-05, rh_FFJ3: 1.290176, rh_FFJ2: 0.618124, rh_FFJ1: 0.0, rh_MFJ4: -4.0e-05, rh_MFJ3: 1.349256,
  rh_MFJ2: 0.590837, rh_MFJ1: 0.0, rh_RFJ4: 9.6e-05, rh_RFJ3: 1.290176, rh_RFJ2: 0.618124, rh_RFJ1: 0.0, rh_LFJ5: 0.0,
  rh_LFJ4: 0.00023, rh_LFJ3: 1.182927, rh_LFJ2: 0.632727, rh_LFJ1: 0.008835, rh_THJ5: 0.678662, rh_THJ4: 1.177611,
  rh_THJ3: 0.20944, rh_THJ2: -0.698132, rh_THJ1: -9.2e-05}
contacts:
- link: rh_ffdistal
  point: [0.000202, -0.005631, 0.024028]
  normal: [5.7e-05, -0.968494, 0.249035]
- link: rh_mfdistal
  point: [0.000201, -0.005469, 0.024658]
  normal: [5.7e-05, -0.968494, 0.249035]
- link: rh_rfdistal
  point: [0.000202, -0.005631, 0.024028]
  normal: [5.7e-05, -0.968494, 0.249035]
- link: rh_lfdistal
  point: [0.000202, -0.005926, 0.02273]
  normal: [9.8e-05, -0.976701, 0.214605]
- link: rh_thdistal
  point: [-0.007715, -0.007062, 0.012938]
  normal: [-0.629997, -0.770197, 0.099507]
- link: rh_thmiddle
  point: [-0.00797, 0.004182, 0.014565]
  normal: [-0.885508, 0.464625, 0.0]
n_evo: 0
notes: a virtual 2 cm-thick plate under the four distal pads (distal joints straight), thumb beneath; no palm contact
  (the Shadow thumb pad cannot face the palm)
