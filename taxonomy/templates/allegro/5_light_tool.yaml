# Authored by tools/templates/author_allegro.py; review with `dexonomy templates check`.
schema_version: 1
hand: allegro
type: 5_light_tool
joint_units: rad
joints: {ffj0: 0.007104, ffj1: 1.312352, ffj2: 1.464445, ffj3: 1.242443, mfj0: -4.0e-06, mfj1: 1.405944, mfj2: 1.40005,
  mfj3: 1.368275, rfj0: -0.007104, rfj1: 1.312352, rfj2: 1.464445, rfj3: 1.242443, thj0: 0.263, thj1: 0.086397,
  thj2: 0.975757, thj3: 0.702369}
contacts:
- link: ff_proximal
  point: [0.0098, 0.000869, 0.034043]
  normal: [1.0, 0.0, 0.0]
- link: ff_medial
  point: [0.0098, 0.00058, 0.020556]
  normal: [1.0, 0.0, 0.0]
- link: ff_tip
  point: [0.011986, -0.000583, 0.015436]
  normal: [0.998818, -0.048598, 0.0]
- link: mf_proximal
  point: [0.0098, 0.0, 0.03563]
  normal: [1.0, 0.0, 0.0]
- link: mf_medial
  point: [0.0098, -0.0, 0.018381]
  normal: [1.0, 0.0, 0.0]
- link: mf_tip
  point: [0.012, -0.0, 0.017338]
  normal: [1.0, -0.0, 0.0]
- link: rf_proximal
  point: [0.0098, -0.000869, 0.034043]
  normal: [1.0, 0.0, 0.0]
- link: rf_medial
  point: [0.0098, -0.00058, 0.020556]
  normal: [1.0, 0.0, 0.0]
- link: rf_tip
  point: [0.011986, 0.000583, 0.015436]
  normal: [0.998818, 0.048598, 0.0]
- link: th_tip
  point: [0.000391, 0.011994, 0.040835]
  normal: [0.032585, 0.999469, 0.0]
n_evo: 0
notes: three phalanges of index, middle and ring round a virtual handle of radius 1.2 cm held off the palm, the
  adducted thumb pressing on it
