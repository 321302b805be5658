# Authored by tools/author_templates.py; review with `dexonomy templates check`.
schema_version: 1
hand: allegro
type: fingertip
joint_units: rad
joints: {ffj0: -0.221998, ffj1: -0.060832, ffj2: 0.968223, ffj3: 0.064229, mfj0: 0.116374, mfj1: 0.020657, mfj2: 0.756475,
  mfj3: 0.193518, rfj0: -0.276048, rfj1: 0.448362, rfj2: 0.293608, rfj3: 0.549408, thj0: 0.95741, thj1: 0.984269,
  thj2: -0.188946, thj3: 0.522966}
contacts:
- link: ff_tip
  point: [0.011959, -0.00058, 0.029806]
  normal: [0.996566, -0.04837, 0.067201]
- link: mf_tip
  point: [0.011991, -0.000401, 0.029219]
  normal: [0.999274, -0.033455, 0.018247]
- link: rf_tip
  point: [0.008902, 0.008046, 0.029094]
  normal: [0.741873, 0.670495, 0.007812]
- link: th_tip
  point: [0.011821, -0.002067, 0.043]
  normal: [0.98505, -0.172268, 0.000226]
n_evo: 0
notes: four fingertips spread on a virtual sphere of radius 11.5 cm, placed by a search for the best grasp quality
  at the alignment's friction (tools/author_templates.py quality_sphere_template)
