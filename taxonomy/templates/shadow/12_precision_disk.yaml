# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 12_precision_disk
joint_units: rad
joints: {rh_FFJ4: -0.185807, rh_FFJ3: 0.500627, rh_FFJ2: 1.18744, rh_FFJ1: 0.149181, rh_MFJ4: -0.101339, rh_MFJ3: 0.499915,
  rh_MFJ2: 0.895752, rh_MFJ1: 0.407366, rh_RFJ4: -0.172066, rh_RFJ3: 0.510788, rh_RFJ2: 0.794837, rh_RFJ1: 0.488418,
  rh_LFJ5: 0.063743, rh_LFJ4: -0.349066, rh_LFJ3: 0.387352, rh_LFJ2: 1.291274, rh_LFJ1: 0.082787, rh_THJ5: 0.455628,
  rh_THJ4: 0.91845, rh_THJ3: -0.20944, rh_THJ2: -0.459798, rh_THJ1: 1.173344}
contacts:
- link: rh_ffdistal
  point: [-0.0051, -0.005276, 0.021701]
  normal: [-0.534012, -0.816235, 0.220436]
- link: rh_mfdistal
  point: [-0.002705, -0.005866, 0.022837]
  normal: [-0.133408, -0.966115, 0.220963]
- link: rh_rfdistal
  point: [0.002735, -0.006041, 0.022035]
  normal: [0.13019, -0.967941, 0.214806]
- link: rh_lfdistal
  point: [0.005179, -0.00506, 0.0221]
  normal: [0.570785, -0.789533, 0.225483]
- link: rh_thdistal
  point: [0.00769, -0.005239, 0.022002]
  normal: [0.697398, -0.685634, 0.208668]
- link: rh_thmiddle
  point: [-0.007826, -0.004444, 0.007861]
  normal: [-0.86958, -0.493792, 0.0]
n_evo: 0
notes: five pads and the thumb middle phalanx round the rim of a virtual disk (4.5 cm radius, 4 cm thick)
