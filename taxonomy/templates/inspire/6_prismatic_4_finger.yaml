# Authored by tools/templates/author_inspire.py; review with `dexonomy templates check`.
schema_version: 1
hand: inspire
type: 6_prismatic_4_finger
joint_units: rad
joints: {thumb_proximal_yaw_joint: 1.307999, thumb_proximal_pitch_joint: 0.264323, index_proximal_joint: 0.527376,
  middle_proximal_joint: 0.532174, ring_proximal_joint: 0.527548, pinky_proximal_joint: 0.520703, thumb_intermediate_joint: 0.352607,
  thumb_distal_joint: 0.176303, index_intermediate_joint: 0.515673, middle_intermediate_joint: 0.520778, ring_intermediate_joint: 0.515855,
  pinky_intermediate_joint: 0.508573}
contacts:
- link: index_intermediate
  point: [-0.005394, 0.027583, -0.00499]
  normal: [-0.997841, -0.059138, 0.028551]
- link: middle_intermediate
  point: [-0.005497, 0.027631, -0.005088]
  normal: [-0.9981, -0.057639, -0.021757]
- link: ring_intermediate
  point: [-0.005405, 0.027762, -0.005006]
  normal: [-0.997856, -0.059157, -0.028004]
- link: pinky_intermediate
  point: [-0.004493, 0.027822, -0.005219]
  normal: [-0.997834, -0.031879, -0.057543]
- link: thumb_distal
  point: [0.013508, 0.015058, -0.003296]
  normal: [-0.258355, 0.952932, 0.158658]
n_evo: 0
notes: the four finger pads opposed by the thumb pad across a virtual bar of radius 2 cm; shaped on the 6 actuated
  joints, coupled joints from the mimic equalities
