# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 24_tip_pinch
joint_units: rad
joints: {rh_FFJ4: 0.08427, rh_FFJ3: 0.488889, rh_FFJ2: 1.216964, rh_FFJ1: 0.210186, rh_MFJ4: 0.0, rh_MFJ3: 1.4,
  rh_MFJ2: 1.4, rh_MFJ1: 1.0, rh_RFJ4: 0.0, rh_RFJ3: 1.4, rh_RFJ2: 1.4, rh_RFJ1: 1.0, rh_LFJ5: 0.0, rh_LFJ4: 0.0,
  rh_LFJ3: 1.4, rh_LFJ2: 1.4, rh_LFJ1: 1.0, rh_THJ5: 0.639011, rh_THJ4: 0.832829, rh_THJ3: -5.2e-05, rh_THJ2: -0.181498,
  rh_THJ1: 0.423198}
contacts:
- link: rh_ffdistal
  point: [0.002263, -0.004561, 0.027648]
  normal: [0.125557, -0.94847, 0.290929]
- link: rh_thdistal
  point: [0.007393, -0.002314, 0.029741]
  normal: [0.691824, -0.545901, 0.472622]
n_evo: 0
notes: index and thumb tips on a virtual 8 mm-radius bead
