# Authored by tools/templates/author_inspire.py; review with `dexonomy templates check`.
schema_version: 1
hand: inspire
type: 14_tripod
joint_units: rad
joints: {thumb_proximal_yaw_joint: 0.851583, thumb_proximal_pitch_joint: 0.301567, index_proximal_joint: 0.498494,
  middle_proximal_joint: 0.575299, ring_proximal_joint: 1.4, pinky_proximal_joint: 1.4, thumb_intermediate_joint: 0.40229,
  thumb_distal_joint: 0.201145, index_intermediate_joint: 0.484943, middle_intermediate_joint: 0.566663, ring_intermediate_joint: 1.444136,
  pinky_intermediate_joint: 1.444136}
contacts:
- link: index_intermediate
  point: [-0.005225, 0.025592, -0.005979]
  normal: [-0.994613, -0.059089, -0.085166]
- link: middle_intermediate
  point: [-0.004141, 0.027903, -0.000614]
  normal: [-0.756707, -0.054897, 0.651445]
- link: thumb_distal
  point: [0.014545, 0.015129, -0.002642]
  normal: [-0.158528, 0.908445, 0.386778]
n_evo: 0
notes: index, middle and thumb pads on a virtual sphere of radius 2 cm; ring and little curled; shaped on the 6
  actuated joints, coupled joints from the mimic equalities
