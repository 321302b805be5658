# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 24_tip_pinch
joint_units: rad
joints: {rh_FFJ4: 0.098571, rh_FFJ3: 0.592949, rh_FFJ2: 0.785183, rh_FFJ1: 0.785183, rh_MFJ4: 0.0, rh_MFJ3: 1.4,
  rh_MFJ2: 1.2, rh_MFJ1: 1.2, rh_RFJ4: 0.0, rh_RFJ3: 1.4, rh_RFJ2: 1.2, rh_RFJ1: 1.2, rh_LFJ5: 0.0, rh_LFJ4: 0.0,
  rh_LFJ3: 1.4, rh_LFJ2: 1.2, rh_LFJ1: 1.2, rh_THJ5: 0.719176, rh_THJ4: 0.841334, rh_THJ3: -0.01474, rh_THJ2: -0.29102,
  rh_THJ1: 0.437387}
contacts:
- link: rh_ffdistal
  point: [0.002156, -0.004186, 0.028682]
  normal: [0.146583, -0.888702, 0.434422]
- link: rh_thdistal
  point: [0.007555, -0.002156, 0.029687]
  normal: [0.746441, -0.518405, 0.41723]
n_evo: 0
notes: index and thumb tips on a virtual 8 mm-radius bead
