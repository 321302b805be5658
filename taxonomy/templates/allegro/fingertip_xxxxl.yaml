# Authored by tools/author_templates.py; review with `dexonomy templates check`.
schema_version: 1
hand: allegro
type: fingertip
joint_units: rad
joints: {ffj0: 0.417581, ffj1: 0.254472, ffj2: 0.913268, ffj3: 0.882488, mfj0: 0.0, mfj1: -0.158117, mfj2: 1.039742,
  mfj3: 0.93211, rfj0: -0.417581, rfj1: 0.254472, rfj2: 0.913268, rfj3: 0.882488, thj0: 1.198127, thj1: 0.966603,
  thj2: -0.122785, thj3: -0.162}
contacts:
- link: ff_tip
  point: [0.005124, -0.009207, 0.034742]
  normal: [0.427008, -0.767255, 0.478523]
- link: mf_tip
  point: [0.006557, 0.0, 0.03905]
  normal: [0.546434, 0.0, 0.837502]
- link: rf_tip
  point: [0.005124, 0.009207, 0.034742]
  normal: [0.427008, 0.767255, 0.478523]
- link: th_tip
  point: [0.011247, -0.001909, 0.023276]
  normal: [0.937215, -0.159118, -0.310339]
n_evo: 0
notes: four fingertip pads spread on a virtual sphere of radius 12 cm that touches the palm, thumb turned to oppose
  the fingers
