# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 7_prismatic_3_finger
joint_units: rad
joints: {rh_FFJ4: -0.000109, rh_FFJ3: 0.238216, rh_FFJ2: 1.551025, rh_FFJ1: 0.0, rh_MFJ4: -0.000201, rh_MFJ3: 0.261998,
  rh_MFJ2: 1.5708, rh_MFJ1: 0.067623, rh_RFJ4: 0.000109, rh_RFJ3: 0.238216, rh_RFJ2: 1.551025, rh_RFJ1: 0.0, rh_LFJ5: 0.0,
  rh_LFJ4: 0.0, rh_LFJ3: 1.4, rh_LFJ2: 1.4, rh_LFJ1: 1.0, rh_THJ5: 0.718524, rh_THJ4: 1.22173, rh_THJ3: 0.130001,
  rh_THJ2: -0.020011, rh_THJ1: -0.039167}
contacts:
- link: rh_ffdistal
  point: [0.00024, -0.003478, 0.029882]
  normal: [-0.001265, -0.782392, 0.622785]
- link: rh_mfdistal
  point: [0.000226, -0.003032, 0.030369]
  normal: [-0.000461, -0.705543, 0.708667]
- link: rh_rfdistal
  point: [0.00024, -0.003478, 0.029882]
  normal: [-0.001265, -0.782392, 0.622785]
- link: rh_thdistal
  point: [-0.006101, -0.005039, 0.026508]
  normal: [-0.509072, -0.813616, 0.280846]
n_evo: 0
notes: index, middle and ring pads side by side on a virtual 1.5 cm-radius bar, thumb opposite
