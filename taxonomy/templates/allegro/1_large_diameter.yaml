# Authored by tools/templates/author_allegro.py; review with `dexonomy templates check`.
schema_version: 1
hand: allegro
type: 1_large_diameter
joint_units: rad
joints: {ffj0: 0.068121, ffj1: 0.661224, ffj2: 1.110369, ffj3: 0.20319, mfj0: -0.0, mfj1: 0.731685, mfj2: 1.107609,
  mfj3: 0.090667, rfj0: -0.068121, rfj1: 0.661224, rfj2: 1.110369, rfj3: 0.203189, thj0: 1.396, thj1: 0.57505, thj2: 0.404643,
  thj3: 0.966331}
contacts:
- link: ff_proximal
  point: [0.0098, 0.000606, 0.021545]
  normal: [1.0, 0.0, 0.0]
- link: ff_medial
  point: [0.0098, 0.003542, 0.030306]
  normal: [1.0, 0.0, 0.0]
- link: ff_tip
  point: [0.011851, 0.001105, 0.007472]
  normal: [0.987573, 0.092092, -0.127355]
- link: mf_proximal
  point: [0.0098, 0.0, 0.022939]
  normal: [1.0, 0.0, 0.0]
- link: mf_medial
  point: [0.0098, 0.0, 0.030631]
  normal: [1.0, 0.0, 0.0]
- link: mf_tip
  point: [0.011664, -0.0, 0.006181]
  normal: [0.972017, 0.0, -0.234912]
- link: rf_proximal
  point: [0.0098, -0.000606, 0.021545]
  normal: [1.0, 0.0, 0.0]
- link: rf_medial
  point: [0.0098, -0.003542, 0.030306]
  normal: [1.0, 0.0, 0.0]
- link: rf_tip
  point: [0.011851, -0.001105, 0.007472]
  normal: [0.987573, -0.092092, -0.127355]
- link: th_tip
  point: [0.011718, -0.00202, 0.044617]
  normal: [0.976474, -0.168369, 0.134723]
- link: th_distal
  point: [0.0098, -0.01375, 0.0314]
  normal: [0.577336, -0.577343, 0.577372]
- link: palm
  point: [0.0111, 0.0, 0.0]
  normal: [0.707105, 0.0, 0.707109]
n_evo: 0
notes: palm, three phalanges of index, middle and ring and the thumb's distal links round a virtual cylinder of
  radius 4 cm
