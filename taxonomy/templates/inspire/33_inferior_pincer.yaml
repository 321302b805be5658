# Authored by tools/templates/author_inspire.py; review with `dexonomy templates check`.
schema_version: 1
hand: inspire
type: 33_inferior_pincer
joint_units: rad
joints: {thumb_proximal_yaw_joint: 1.0e-06, thumb_proximal_pitch_joint: 0.355457, index_proximal_joint: 0.905883,
  middle_proximal_joint: 1.4, ring_proximal_joint: 1.4, pinky_proximal_joint: 1.4, thumb_intermediate_joint: 0.47418,
  thumb_distal_joint: 0.23709, index_intermediate_joint: 0.9184, middle_intermediate_joint: 1.444136, ring_intermediate_joint: 1.444136,
  pinky_intermediate_joint: 1.444136}
contacts:
- link: index_intermediate
  point: [-0.003783, 0.013819, -0.001446]
  normal: [-0.816137, -0.053887, 0.57534]
- link: index_proximal
  point: [-0.007088, 0.024143, -0.00068]
  normal: [-0.854438, 0.082259, 0.513001]
- link: thumb_distal
  point: [0.003178, 0.008607, -0.001678]
  normal: [-0.56805, 0.708872, 0.418114]
- link: thumb_intermediate
  point: [0.013741, 0.012747, -0.002688]
  normal: [-0.288791, 0.900595, 0.32485]
n_evo: 0
notes: both links of the index against the thumb's distal links round a virtual sphere of radius 1.8 cm; others
  curled; shaped on the 6 actuated joints, coupled joints from the mimic equalities
