# Authored by tools/templates/author_inspire.py; review with `dexonomy templates check`.
schema_version: 1
hand: inspire
type: 27_quadpod
joint_units: rad
joints: {thumb_proximal_yaw_joint: 1.271112, thumb_proximal_pitch_joint: 0.294699, index_proximal_joint: 0.437498,
  middle_proximal_joint: 0.363944, ring_proximal_joint: 0.490258, pinky_proximal_joint: 1.4, thumb_intermediate_joint: 0.393128,
  thumb_distal_joint: 0.196564, index_intermediate_joint: 0.420043, middle_intermediate_joint: 0.341783, ring_intermediate_joint: 0.476179,
  pinky_intermediate_joint: 1.444136}
contacts:
- link: index_intermediate
  point: [-0.004145, 0.023404, -0.008939]
  normal: [-0.816137, -0.053887, -0.575341]
- link: middle_intermediate
  point: [-0.005049, 0.020288, -0.004439]
  normal: [-0.996715, -0.05717, 0.057367]
- link: ring_intermediate
  point: [-0.0038, 0.025191, -0.000521]
  normal: [-0.689548, -0.057123, 0.721984]
- link: thumb_distal
  point: [0.015353, 0.01529, -0.002773]
  normal: [-0.087885, 0.939558, 0.330917]
n_evo: 0
notes: index, middle, ring and thumb pads on a virtual sphere of radius 2.5 cm; little curled; shaped on the 6 actuated
  joints, coupled joints from the mimic equalities
