# Authored by tools/templates/author_inspire.py; review with `dexonomy templates check`.
schema_version: 1
hand: inspire
type: 28_sphere_3_finger
joint_units: rad
joints: {thumb_proximal_yaw_joint: 1.167918, thumb_proximal_pitch_joint: 0.187299, index_proximal_joint: 0.526325,
  middle_proximal_joint: 0.442656, ring_proximal_joint: 0.544542, pinky_proximal_joint: 1.419333, thumb_intermediate_joint: 0.249857,
  thumb_distal_joint: 0.124928, index_intermediate_joint: 0.514555, middle_intermediate_joint: 0.425531, ring_intermediate_joint: 0.533938,
  pinky_intermediate_joint: 1.464706}
contacts:
- link: index_proximal
  point: [-0.007272, 0.023734, -0.01105]
  normal: [-0.911888, 0.098214, -0.398516]
- link: index_intermediate
  point: [-0.004067, 0.01655, -0.00835]
  normal: [-0.89389, -0.052869, -0.445159]
- link: middle_proximal
  point: [-0.008297, 0.018843, -0.005264]
  normal: [-0.988187, 0.153251, 2.0e-06]
- link: middle_intermediate
  point: [-0.004555, 0.01151, -0.004753]
  normal: [-0.99822, -0.058015, 0.013815]
- link: ring_proximal
  point: [-0.007176, 0.024404, -0.000895]
  normal: [-0.911884, 0.098236, 0.398518]
- link: ring_intermediate
  point: [-0.004116, 0.017566, -0.001629]
  normal: [-0.89389, -0.052869, 0.445159]
- link: thumb_distal
  point: [0.003943, 0.009165, -0.001584]
  normal: [-0.568051, 0.708874, 0.41811]
- link: thumb_intermediate
  point: [0.011696, 0.01205, -0.002841]
  normal: [-0.343464, 0.8784, 0.332334]
- link: hand_base_link
  point: [-0.0161, -0.1281, -0.007686]
  normal: [-0.707074, -0.707139, 0.0]
n_evo: 0
notes: palm, both links of index, middle and ring and the thumb round a virtual sphere of radius 3.5 cm; little
  curled; shaped on the 6 actuated joints, coupled joints from the mimic equalities
