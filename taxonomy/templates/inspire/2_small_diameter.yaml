# Authored by tools/templates/author_inspire.py; review with `dexonomy templates check`.
schema_version: 1
hand: inspire
type: 2_small_diameter
joint_units: rad
joints: {thumb_proximal_yaw_joint: 0.768218, thumb_proximal_pitch_joint: 0.394297, index_proximal_joint: 0.908879,
  middle_proximal_joint: 0.916772, ring_proximal_joint: 0.908134, pinky_proximal_joint: 0.864058, thumb_intermediate_joint: 0.525992,
  thumb_distal_joint: 0.262996, index_intermediate_joint: 0.921588, middle_intermediate_joint: 0.929986, ring_intermediate_joint: 0.920796,
  pinky_intermediate_joint: 0.873899}
contacts:
- link: index_proximal
  point: [-0.007987, 0.02084, -0.005957]
  normal: [-0.988187, 0.153251, 2.0e-06]
- link: index_intermediate
  point: [-0.004455, 0.011733, -0.00499]
  normal: [-0.998129, -0.059155, 0.015469]
- link: middle_proximal
  point: [-0.007995, 0.020787, -0.0061]
  normal: [-0.988187, 0.153251, 2.0e-06]
- link: middle_intermediate
  point: [-0.004595, 0.012083, -0.005206]
  normal: [-0.99822, -0.058015, 0.013815]
- link: ring_proximal
  point: [-0.007972, 0.020933, -0.006308]
  normal: [-0.988187, 0.153251, 2.0e-06]
- link: ring_intermediate
  point: [-0.00446, 0.011824, -0.004996]
  normal: [-0.998138, -0.059174, -0.014784]
- link: pinky_proximal
  point: [-0.007974, 0.020925, -0.006426]
  normal: [-0.988187, 0.153251, 2.0e-06]
- link: pinky_intermediate
  point: [-0.003912, 0.010364, -0.005605]
  normal: [-0.998063, -0.032026, -0.053335]
- link: thumb_distal
  point: [0.003398, 0.009346, -0.008341]
  normal: [-0.623516, 0.778585, -0.07095]
- link: hand_base_link
  point: [-0.0161, -0.1281, 0.0032]
  normal: [-0.707046, -0.707167, 0.0]
n_evo: 0
notes: palm, both links of the four fingers and the thumb tip round a virtual cylinder of radius 1.5 cm; shaped
  on the 6 actuated joints, coupled joints from the mimic equalities
