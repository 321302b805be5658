# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 22_parallel_extension
joint_units: rad
joints: {rh_FFJ4: -0.000337, rh_FFJ3: 1.557919, rh_FFJ2: 0.05865, rh_FFJ1: 0.05865, rh_MFJ4: 0.00055, rh_MFJ3: 1.5708,
  rh_MFJ2: 0.108859, rh_MFJ1: 0.108859, rh_RFJ4: 0.000337, rh_RFJ3: 1.557919, rh_RFJ2: 0.05865, rh_RFJ1: 0.05865,
  rh_LFJ5: 0.010849, rh_LFJ4: -0.005751, rh_LFJ3: 1.381261, rh_LFJ2: 0.162884, rh_LFJ1: 0.162884, rh_THJ5: 0.678662,
  rh_THJ4: 1.177611, rh_THJ3: 0.20944, rh_THJ2: -0.698132, rh_THJ1: -9.2e-05}
contacts:
- link: rh_ffmiddle
  point: [3.0e-06, -0.009, 0.013415]
  normal: [0.000283, -1.0, 0.0]
- link: rh_ffdistal
  point: [0.000248, -0.006382, 0.020475]
  normal: [-0.002044, -0.983558, 0.180578]
- link: rh_mfmiddle
  point: [-4.0e-06, -0.009, 0.015242]
  normal: [-0.000461, -1.0, 0.0]
- link: rh_mfdistal
  point: [0.000188, -0.006081, 0.022024]
  normal: [9.8e-05, -0.976701, 0.214605]
- link: rh_rfmiddle
  point: [3.0e-06, -0.009, 0.013415]
  normal: [0.000283, -1.0, 0.0]
- link: rh_rfdistal
  point: [0.000248, -0.006382, 0.020475]
  normal: [-0.002044, -0.983558, 0.180578]
- link: rh_lfmiddle
  point: [-4.0e-05, -0.009, 0.012094]
  normal: [-0.00446, -0.99999, 0.0]
- link: rh_lfdistal
  point: [0.000105, -0.006262, 0.021129]
  normal: [-0.002044, -0.983558, 0.180578]
- link: rh_thdistal
  point: [-0.007715, -0.007062, 0.012938]
  normal: [-0.629997, -0.770197, 0.099507]
- link: rh_thmiddle
  point: [-0.00797, 0.004182, 0.014565]
  normal: [-0.885508, 0.464625, 0.0]
n_evo: 0
notes: a virtual 2 cm-thick board under the straight fingers (flexed at the knuckles), thumb beneath; no palm contact
  (the Shadow thumb pad cannot face the palm)
