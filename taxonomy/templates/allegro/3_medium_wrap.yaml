# Authored by tools/templates/author_allegro.py; review with `dexonomy templates check`.
schema_version: 1
hand: allegro
type: 3_medium_wrap
joint_units: rad
joints: {ffj0: -0.09115, ffj1: 1.37784, ffj2: 0.958531, ffj3: 0.56493, mfj0: 0.0, mfj1: 1.459989, mfj2: 0.812619,
  mfj3: 0.827791, rfj0: 0.09115, rfj1: 1.37784, rfj2: 0.958531, rfj3: 0.56493, thj0: 0.263002, thj1: -0.105, thj2: -0.097849,
  thj3: 1.093282}
contacts:
- link: ff_proximal
  point: [0.0098, 0.003743, 0.034128]
  normal: [1.0, 0.0, 0.0]
- link: ff_medial
  point: [0.0098, 0.000412, 0.022447]
  normal: [1.0, 0.0, 0.0]
- link: ff_tip
  point: [0.011956, -0.001006, 0.008779]
  normal: [0.996309, -0.08385, -0.018391]
- link: mf_proximal
  point: [0.0098, -0.0, 0.037294]
  normal: [1.0, 0.0, 0.0]
- link: mf_medial
  point: [0.0098, 0.0, 0.017637]
  normal: [1.0, 0.0, 0.0]
- link: mf_tip
  point: [0.012, 0.0, 0.015197]
  normal: [1.0, 0.0, 0.0]
- link: rf_proximal
  point: [0.0098, -0.003743, 0.034128]
  normal: [1.0, 0.0, 0.0]
- link: rf_medial
  point: [0.0098, -0.000412, 0.022447]
  normal: [1.0, 0.0, 0.0]
- link: rf_tip
  point: [0.011956, 0.001006, 0.008779]
  normal: [0.996309, 0.08385, -0.018391]
- link: th_tip
  point: [0.006052, 0.008234, 0.04929]
  normal: [0.504332, 0.686194, 0.524201]
- link: palm
  point: [0.0111, 0.0, -0.01864]
  normal: [1.0, 0.0, 0.0]
n_evo: 0
notes: palm, three phalanges of index, middle and ring and the thumb tip round a virtual cylinder of radius 3 cm
