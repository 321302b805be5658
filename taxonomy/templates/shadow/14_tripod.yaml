# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 14_tripod
joint_units: rad
joints: {rh_FFJ4: -0.349066, rh_FFJ3: 0.075337, rh_FFJ2: 1.5708, rh_FFJ1: 0.240201, rh_MFJ4: 0.262759, rh_MFJ3: 0.504088,
  rh_MFJ2: 1.344298, rh_MFJ1: 0.0, rh_RFJ4: 0.0, rh_RFJ3: 1.4, rh_RFJ2: 1.4, rh_RFJ1: 1.0, rh_LFJ5: 0.0, rh_LFJ4: 0.0,
  rh_LFJ3: 1.4, rh_LFJ2: 1.4, rh_LFJ1: 1.0, rh_THJ5: 0.817887, rh_THJ4: 0.906905, rh_THJ3: -0.20944, rh_THJ2: -0.306142,
  rh_THJ1: 0.038338}
contacts:
- link: rh_ffdistal
  point: [-0.003025, -0.001804, 0.030993]
  normal: [-0.331609, -0.461719, 0.82271]
- link: rh_mfdistal
  point: [0.006122, -0.003268, 0.024573]
  normal: [0.789373, -0.567129, 0.235063]
- link: rh_thdistal
  point: [0.007838, -0.003963, 0.025153]
  normal: [0.729173, -0.638398, 0.246486]
n_evo: 0
notes: index, middle and thumb pads on a virtual 2 cm-radius ball
