# Authored by tools/templates/author_allegro.py; review with `dexonomy templates check`.
schema_version: 1
hand: allegro
type: 28_sphere_3_finger
joint_units: rad
joints: {ffj0: -0.266127, ffj1: 0.908073, ffj2: 0.536669, ffj3: 1.117834, mfj0: -0.177188, mfj1: 0.457267, mfj2: 1.363752,
  mfj3: -0.067687, rfj0: 0.07512, rfj1: 0.98445, rfj2: 0.672893, rfj3: 1.337508, thj0: 1.279599, thj1: -0.104995,
  thj2: 0.661107, thj3: 1.241379}
contacts:
- link: ff_proximal
  point: [0.0098, -0.01375, 0.040999]
  normal: [0.707078, -0.707136, 0.0]
- link: ff_medial
  point: [0.0098, -0.01375, 0.012728]
  normal: [0.707078, -0.707136, 0.0]
- link: ff_tip
  point: [0.009979, -0.006651, 0.029428]
  normal: [0.831595, -0.554238, 0.035636]
- link: mf_proximal
  point: [0.0098, 0.009041, 0.013278]
  normal: [1.0, 0.0, 0.0]
- link: mf_medial
  point: [0.0098, 0.009041, 0.0384]
  normal: [0.707102, 0.0, 0.707111]
- link: mf_tip
  point: [0.011566, 0.002088, 0.006579]
  normal: [0.963862, 0.173976, -0.20175]
- link: rf_proximal
  point: [0.0098, 0.01375, 0.038929]
  normal: [0.707099, 0.707115, 0.0]
- link: rf_medial
  point: [0.0098, 0.01375, 0.013031]
  normal: [0.707098, 0.707116, 0.0]
- link: rf_tip
  point: [0.007737, 0.009114, 0.030038]
  normal: [0.644766, 0.759467, 0.086529]
- link: th_tip
  point: [0.005225, 0.010581, 0.045177]
  normal: [0.435382, 0.881784, 0.181382]
- link: th_distal
  point: [0.0098, 0.01375, 0.0314]
  normal: [0.577357, 0.577339, 0.577355]
- link: palm
  point: [0.0111, 0.0, 0.0]
  normal: [0.707091, 0.0, 0.707123]
n_evo: 0
notes: palm, three phalanges of index, middle and ring and the thumb round a virtual sphere of radius 4 cm
