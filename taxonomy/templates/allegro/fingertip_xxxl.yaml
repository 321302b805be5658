# Authored by tools/author_templates.py; review with `dexonomy templates check`.
schema_version: 1
hand: allegro
type: fingertip
joint_units: rad
joints: {ffj0: 0.344954, ffj1: 0.387267, ffj2: 0.787729, ffj3: 0.79211, mfj0: 0.0, mfj1: 0.030466, mfj2: 0.808219,
  mfj3: 0.846108, rfj0: -0.344954, rfj1: 0.387267, rfj2: 0.787729, rfj3: 0.79211, thj0: 1.170562, thj1: 0.925004,
  thj2: 0.021233, thj3: -0.12932}
contacts:
- link: ff_tip
  point: [0.006855, -0.008859, 0.033304]
  normal: [0.571287, -0.738224, 0.358686]
- link: mf_tip
  point: [0.009462, 0.0, 0.03638]
  normal: [0.788535, 0.0, 0.61499]
- link: rf_tip
  point: [0.006855, 0.008859, 0.033304]
  normal: [0.571287, 0.738224, 0.358686]
- link: th_tip
  point: [0.01127, -0.001798, 0.02329]
  normal: [0.939128, -0.149841, -0.30917]
n_evo: 0
notes: four fingertip pads spread on a virtual sphere of radius 10.5 cm that touches the palm, thumb turned to oppose
  the fingers
