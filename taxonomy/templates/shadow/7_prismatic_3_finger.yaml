# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 7_prismatic_3_finger
joint_units: rad
joints: {rh_FFJ4: -0.000219, rh_FFJ3: 0.347111, rh_FFJ2: 0.946891, rh_FFJ1: 0.946891, rh_MFJ4: -0.000302, rh_MFJ3: 0.372862,
  rh_MFJ2: 0.985494, rh_MFJ1: 0.985494, rh_RFJ4: 0.000219, rh_RFJ3: 0.347111, rh_RFJ2: 0.946891, rh_RFJ1: 0.946891,
  rh_LFJ5: 0.0, rh_LFJ4: 0.0, rh_LFJ3: 1.4, rh_LFJ2: 1.2, rh_LFJ1: 1.2, rh_THJ5: 0.718524, rh_THJ4: 1.22173, rh_THJ3: 0.130001,
  rh_THJ2: -0.020011, rh_THJ1: -0.039167}
contacts:
- link: rh_ffdistal
  point: [0.000205, -0.001381, 0.031513]
  normal: [2.9e-05, -0.42186, 0.906661]
- link: rh_mfdistal
  point: [0.000211, -0.00076, 0.031763]
  normal: [1.5e-05, -0.319764, 0.947497]
- link: rh_rfdistal
  point: [0.000205, -0.001381, 0.031513]
  normal: [2.9e-05, -0.42186, 0.906661]
- link: rh_thdistal
  point: [-0.006101, -0.005039, 0.026508]
  normal: [-0.509072, -0.813616, 0.280846]
n_evo: 0
notes: index, middle and ring pads side by side on a virtual 1.5 cm-radius bar, thumb opposite
