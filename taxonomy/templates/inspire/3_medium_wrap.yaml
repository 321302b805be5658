# Authored by tools/templates/author_inspire.py; review with `dexonomy templates check`.
schema_version: 1
hand: inspire
type: 3_medium_wrap
joint_units: rad
joints: {thumb_proximal_yaw_joint: 1.307999, thumb_proximal_pitch_joint: 0.288682, index_proximal_joint: 0.599924,
  middle_proximal_joint: 0.607792, ring_proximal_joint: 0.599506, pinky_proximal_joint: 0.569366, thumb_intermediate_joint: 0.385101,
  thumb_distal_joint: 0.192551, index_intermediate_joint: 0.592863, middle_intermediate_joint: 0.601235, ring_intermediate_joint: 0.592418,
  pinky_intermediate_joint: 0.56035}
contacts:
- link: index_proximal
  point: [-0.008057, 0.020389, -0.005981]
  normal: [-0.988187, 0.153251, 2.0e-06]
- link: index_intermediate
  point: [-0.004463, 0.011874, -0.00499]
  normal: [-0.998126, -0.059155, 0.015689]
- link: middle_proximal
  point: [-0.008063, 0.020347, -0.0061]
  normal: [-0.988187, 0.153251, 2.0e-06]
- link: middle_intermediate
  point: [-0.004599, 0.01215, -0.005247]
  normal: [-0.9981, -0.057639, -0.021757]
- link: ring_proximal
  point: [-0.008037, 0.020515, -0.006271]
  normal: [-0.988187, 0.153251, 2.0e-06]
- link: ring_intermediate
  point: [-0.004463, 0.01202, -0.005157]
  normal: [-0.996954, -0.059116, -0.050882]
- link: pinky_proximal
  point: [-0.007988, 0.020832, -0.006327]
  normal: [-0.988187, 0.153251, 2.0e-06]
- link: pinky_intermediate
  point: [-0.003906, 0.010692, -0.00591]
  normal: [-0.99728, -0.031903, -0.066442]
- link: thumb_distal
  point: [0.005441, 0.010889, -0.003103]
  normal: [-0.612863, 0.77702, 0.14366]
- link: hand_base_link
  point: [-0.0161, -0.1281, 0.0032]
  normal: [-0.707063, -0.707151, 0.0]
n_evo: 0
notes: palm, both links of the four fingers and the thumb tip round a virtual cylinder of radius 2.5 cm; shaped
  on the 6 actuated joints, coupled joints from the mimic equalities
