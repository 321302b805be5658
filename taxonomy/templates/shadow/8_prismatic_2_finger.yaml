# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 8_prismatic_2_finger
joint_units: rad
joints: {rh_FFJ4: -0.000109, rh_FFJ3: 0.238216, rh_FFJ2: 1.551025, rh_FFJ1: 0.0, rh_MFJ4: -0.000201, rh_MFJ3: 0.261998,
  rh_MFJ2: 1.5708, rh_MFJ1: 0.067623, rh_RFJ4: 0.0, rh_RFJ3: 1.4, rh_RFJ2: 1.4, rh_RFJ1: 1.0, rh_LFJ5: 0.0, rh_LFJ4: 0.0,
  rh_LFJ3: 1.4, rh_LFJ2: 1.4, rh_LFJ1: 1.0, rh_THJ5: 0.696859, rh_THJ4: 1.22173, rh_THJ3: -0.017159, rh_THJ2: -0.126267,
  rh_THJ1: 0.06998}
contacts:
- link: rh_ffdistal
  point: [0.00024, -0.003478, 0.029882]
  normal: [-0.001265, -0.782392, 0.622785]
- link: rh_mfdistal
  point: [0.000226, -0.003032, 0.030369]
  normal: [-0.000461, -0.705543, 0.708667]
- link: rh_thdistal
  point: [-0.005458, -0.005484, 0.026311]
  normal: [-0.441061, -0.850807, 0.285646]
n_evo: 0
notes: index and middle pads side by side on a virtual 1.5 cm-radius bar across the fingers, thumb opposite
