# Authored by tools/templates/author_inspire.py; review with `dexonomy templates check`.
schema_version: 1
hand: inspire
type: 2_small_diameter
joint_units: rad
joints: {thumb_proximal_yaw_joint: 0.081195, thumb_proximal_pitch_joint: 0.000104, index_proximal_joint: 0.983674,
  middle_proximal_joint: 0.990652, ring_proximal_joint: 0.983005, pinky_proximal_joint: 0.944188, thumb_intermediate_joint: 0.000138,
  thumb_distal_joint: 6.9e-05, index_intermediate_joint: 1.001169, middle_intermediate_joint: 1.008594, ring_intermediate_joint: 1.000458,
  pinky_intermediate_joint: 0.959157}
contacts:
- link: index_proximal
  point: [-0.008135, 0.019884, -0.005885]
  normal: [-0.988187, 0.153251, 2.0e-06]
- link: index_intermediate
  point: [-0.004531, 0.013026, -0.00499]
  normal: [-0.998096, -0.059153, 0.017483]
- link: middle_proximal
  point: [-0.008144, 0.019827, -0.0061]
  normal: [-0.988187, 0.153251, 2.0e-06]
- link: middle_intermediate
  point: [-0.004672, 0.013413, -0.005206]
  normal: [-0.99822, -0.058015, 0.013815]
- link: ring_proximal
  point: [-0.008122, 0.019971, -0.006415]
  normal: [-0.988187, 0.153251, 2.0e-06]
- link: ring_intermediate
  point: [-0.004536, 0.013108, -0.004997]
  normal: [-0.998106, -0.059172, -0.016831]
- link: pinky_proximal
  point: [-0.008115, 0.020016, -0.006633]
  normal: [-0.988187, 0.153251, 2.0e-06]
- link: pinky_intermediate
  point: [-0.00396, 0.011563, -0.005429]
  normal: [-0.998063, -0.032026, -0.053335]
- link: hand_base_link
  point: [-0.0161, -0.1281, 0.0032]
  normal: [-0.707081, -0.707132, 0.0]
n_evo: 0
notes: palm and both links of the four fingers round a virtual cylinder of radius 1.5 cm; thumb swung aside; shaped
  on the 6 actuated joints, coupled joints from the mimic equalities
