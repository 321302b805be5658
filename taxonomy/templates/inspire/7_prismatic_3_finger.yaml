# Authored by tools/templates/author_inspire.py; review with `dexonomy templates check`.
schema_version: 1
hand: inspire
type: 7_prismatic_3_finger
joint_units: rad
joints: {thumb_proximal_yaw_joint: 1.307999, thumb_proximal_pitch_joint: 0.231887, index_proximal_joint: 0.575293,
  middle_proximal_joint: 0.579419, ring_proximal_joint: 0.575341, pinky_proximal_joint: 1.4, thumb_intermediate_joint: 0.309337,
  thumb_distal_joint: 0.154669, index_intermediate_joint: 0.566656, middle_intermediate_joint: 0.571046, ring_intermediate_joint: 0.566707,
  pinky_intermediate_joint: 1.444136}
contacts:
- link: index_intermediate
  point: [-0.005655, 0.031989, -0.00499]
  normal: [-0.997806, -0.059136, 0.029774]
- link: middle_intermediate
  point: [-0.005753, 0.032053, -0.005042]
  normal: [-0.9981, -0.057639, -0.021757]
- link: ring_intermediate
  point: [-0.005665, 0.032155, -0.005008]
  normal: [-0.997821, -0.059155, -0.029218]
- link: thumb_distal
  point: [0.012222, 0.014636, -0.00322]
  normal: [-0.34195, 0.918802, 0.19716]
n_evo: 0
notes: index, middle and ring pads opposed by the thumb pad across a virtual bar of radius 2 cm; little curled;
  shaped on the 6 actuated joints, coupled joints from the mimic equalities
