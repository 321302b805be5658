# Authored by tools/author_templates.py; review with `dexonomy templates check`.
schema_version: 1
hand: allegro
type: fingertip
joint_units: rad
joints: {ffj0: 0.016013, ffj1: 0.68973, ffj2: 0.769507, ffj3: 0.702757, mfj0: 0.0, mfj1: 0.463458, mfj2: 0.772236,
  mfj3: 0.759444, rfj0: -0.016013, rfj1: 0.68973, rfj2: 0.769507, rfj3: 0.702757, thj0: 1.062761, thj1: 1.037271,
  thj2: 0.364903, thj3: 0.608267}
contacts:
- link: ff_tip
  point: [0.006467, -0.008128, 0.035009]
  normal: [0.538933, -0.677356, 0.50074]
- link: mf_tip
  point: [0.009235, 0.0, 0.036662]
  normal: [0.76959, 0.0, 0.638539]
- link: rf_tip
  point: [0.006467, 0.008128, 0.035009]
  normal: [0.538933, 0.677356, 0.50074]
- link: th_tip
  point: [0.010456, -0.004432, 0.046875]
  normal: [0.871364, -0.369367, 0.322944]
n_evo: 0
notes: four fingertip pads on a virtual sphere of radius 6.5 cm, thumb turned to oppose the fingers
