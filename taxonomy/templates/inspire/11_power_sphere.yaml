# Authored by tools/templates/author_inspire.py; review with `dexonomy templates check`.
schema_version: 1
hand: inspire
type: 11_power_sphere
joint_units: rad
joints: {thumb_proximal_yaw_joint: 1.307999, thumb_proximal_pitch_joint: 0.095127, index_proximal_joint: 0.515415,
  middle_proximal_joint: 0.413867, ring_proximal_joint: 0.436096, pinky_proximal_joint: 0.59669, thumb_intermediate_joint: 0.126899,
  thumb_distal_joint: 0.06345, index_intermediate_joint: 0.502947, middle_intermediate_joint: 0.3949, ring_intermediate_joint: 0.418552,
  pinky_intermediate_joint: 0.589422}
contacts:
- link: index_intermediate
  point: [-0.004232, 0.025722, -0.009032]
  normal: [-0.816137, -0.053886, -0.57534]
- link: middle_intermediate
  point: [-0.004912, 0.018857, -0.006185]
  normal: [-0.987089, -0.057397, -0.149536]
- link: ring_intermediate
  point: [-0.004612, 0.020495, -0.002505]
  normal: [-0.962425, -0.056818, 0.265535]
- link: pinky_intermediate
  point: [-0.002866, 0.028781, -8.9e-05]
  normal: [-0.670138, -0.008116, 0.742192]
- link: thumb_distal
  point: [0.004521, 0.009586, -0.001514]
  normal: [-0.568052, 0.708874, 0.418109]
- link: thumb_intermediate
  point: [0.013024, 0.012558, -0.002812]
  normal: [-0.338752, 0.86587, 0.368125]
n_evo: 0
notes: the four fingers' distal links and the thumb round a virtual sphere of radius 4 cm close to the palm; shaped
  on the 6 actuated joints, coupled joints from the mimic equalities
