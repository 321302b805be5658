# Authored by tools/templates/author_inspire.py; review with `dexonomy templates check`.
schema_version: 1
hand: inspire
type: 2_small_diameter
joint_units: rad
joints: {thumb_proximal_yaw_joint: 1.307999, thumb_proximal_pitch_joint: 0.361449, index_proximal_joint: 0.716885,
  middle_proximal_joint: 0.725221, ring_proximal_joint: 0.715945, pinky_proximal_joint: 0.679262, thumb_intermediate_joint: 0.482174,
  thumb_distal_joint: 0.241087, index_intermediate_joint: 0.717309, middle_intermediate_joint: 0.726178, ring_intermediate_joint: 0.716309,
  pinky_intermediate_joint: 0.677278}
contacts:
- link: index_proximal
  point: [-0.007998, 0.02077, -0.00598]
  normal: [-0.988187, 0.153251, 2.0e-06]
- link: index_intermediate
  point: [-0.004445, 0.011564, -0.00499]
  normal: [-0.998133, -0.059155, 0.015206]
- link: middle_proximal
  point: [-0.008005, 0.020725, -0.0061]
  normal: [-0.988187, 0.153251, 2.0e-06]
- link: middle_intermediate
  point: [-0.004583, 0.011866, -0.00525]
  normal: [-0.9981, -0.057639, -0.021757]
- link: ring_proximal
  point: [-0.007982, 0.020872, -0.006274]
  normal: [-0.988187, 0.153251, 2.0e-06]
- link: ring_intermediate
  point: [-0.004447, 0.011675, -0.005076]
  normal: [-0.996954, -0.059116, -0.050882]
- link: pinky_proximal
  point: [-0.007954, 0.021052, -0.006344]
  normal: [-0.988187, 0.153251, 2.0e-06]
- link: pinky_intermediate
  point: [-0.003893, 0.01029, -0.005908]
  normal: [-0.99728, -0.031903, -0.066442]
- link: thumb_distal
  point: [0.005877, 0.011159, -0.002778]
  normal: [-0.608618, 0.774472, 0.172563]
- link: hand_base_link
  point: [-0.0161, -0.1281, 0.0032]
  normal: [-0.707054, -0.70716, 0.0]
n_evo: 0
notes: palm, both links of the four fingers and the thumb tip round a virtual cylinder of radius 2 cm; shaped on
  the 6 actuated joints, coupled joints from the mimic equalities
