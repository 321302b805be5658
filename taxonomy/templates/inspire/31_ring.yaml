# Authored by tools/templates/author_inspire.py; review with `dexonomy templates check`.
schema_version: 1
hand: inspire
type: 31_ring
joint_units: rad
joints: {thumb_proximal_yaw_joint: 1.307999, thumb_proximal_pitch_joint: 0.372608, index_proximal_joint: 0.75976,
  middle_proximal_joint: 0.780761, ring_proximal_joint: 0.6, pinky_proximal_joint: 0.6, thumb_intermediate_joint: 0.497059,
  thumb_distal_joint: 0.24853, index_intermediate_joint: 0.762927, middle_intermediate_joint: 0.785272, ring_intermediate_joint: 0.592944,
  pinky_intermediate_joint: 0.592944}
contacts:
- link: index_intermediate
  point: [-0.004473, 0.012035, -0.00499]
  normal: [-0.998122, -0.059155, 0.015939]
- link: index_proximal
  point: [-0.00821, 0.019399, -0.005903]
  normal: [-0.988187, 0.153251, 2.0e-06]
- link: middle_proximal
  point: [-0.008155, 0.019756, -0.0061]
  normal: [-0.988187, 0.153251, 2.0e-06]
- link: thumb_distal
  point: [0.003924, 0.009623, -0.002769]
  normal: [-0.608618, 0.774472, 0.172563]
- link: thumb_intermediate
  point: [0.012872, 0.012705, -0.003561]
  normal: [-0.310226, 0.931124, 0.191751]
- link: hand_base_link
  point: [-0.0161, -0.1281, 0.0032]
  normal: [-0.707059, -0.707155, 0.0]
n_evo: 0
notes: index wrapped round a virtual cylinder of radius 2 cm against the thumb, middle proximal and palm support;
  shaped on the 6 actuated joints, coupled joints from the mimic equalities
