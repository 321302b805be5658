# Authored by tools/templates/author_inspire.py; review with `dexonomy templates check`.
schema_version: 1
hand: inspire
type: 9_palmar_pinch
joint_units: rad
joints: {thumb_proximal_yaw_joint: 0.412186, thumb_proximal_pitch_joint: 0.358956, index_proximal_joint: 0.68018,
  middle_proximal_joint: 1.4, ring_proximal_joint: 1.4, pinky_proximal_joint: 1.4, thumb_intermediate_joint: 0.478847,
  thumb_distal_joint: 0.239423, index_intermediate_joint: 0.678255, middle_intermediate_joint: 1.444136, ring_intermediate_joint: 1.444136,
  pinky_intermediate_joint: 1.444136}
contacts:
- link: index_intermediate
  point: [-0.004143, 0.023356, -0.001063]
  normal: [-0.816132, -0.053893, 0.575346]
- link: thumb_distal
  point: [0.013339, 0.014002, -0.001174]
  normal: [-0.156617, 0.723786, 0.672016]
n_evo: 0
notes: index and thumb pads pinching a virtual sphere of radius 1.2 cm; other fingers curled; shaped on the 6 actuated
  joints, coupled joints from the mimic equalities
