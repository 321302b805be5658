# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 8_prismatic_2_finger
joint_units: rad
joints: {rh_FFJ4: -0.000219, rh_FFJ3: 0.347111, rh_FFJ2: 0.946891, rh_FFJ1: 0.946891, rh_MFJ4: -0.000302, rh_MFJ3: 0.372862,
  rh_MFJ2: 0.985494, rh_MFJ1: 0.985494, rh_RFJ4: 0.0, rh_RFJ3: 1.4, rh_RFJ2: 1.2, rh_RFJ1: 1.2, rh_LFJ5: 0.0, rh_LFJ4: 0.0,
  rh_LFJ3: 1.4, rh_LFJ2: 1.2, rh_LFJ1: 1.2, rh_THJ5: 0.696859, rh_THJ4: 1.22173, rh_THJ3: -0.017159, rh_THJ2: -0.126267,
  rh_THJ1: 0.06998}
contacts:
- link: rh_ffdistal
  point: [0.000205, -0.001381, 0.031513]
  normal: [2.9e-05, -0.42186, 0.906661]
- link: rh_mfdistal
  point: [0.000211, -0.00076, 0.031763]
  normal: [1.5e-05, -0.319764, 0.947497]
- link: rh_thdistal
  point: [-0.005458, -0.005484, 0.026311]
  normal: [-0.441061, -0.850807, 0.285646]
n_evo: 0
notes: index and middle pads side by side on a virtual 1.5 cm-radius bar across the fingers, thumb opposite
