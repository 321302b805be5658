# Authored by tools/templates/author_inspire.py; review with `dexonomy templates check`.
schema_version: 1
hand: inspire
type: 26_sphere_4_finger
joint_units: rad
joints: {thumb_proximal_yaw_joint: 1.191293, thumb_proximal_pitch_joint: 0.04246, index_proximal_joint: 0.379052,
  middle_proximal_joint: 0.253414, ring_proximal_joint: 0.267015, pinky_proximal_joint: 0.41638, thumb_intermediate_joint: 0.056641,
  thumb_distal_joint: 0.028321, index_intermediate_joint: 0.357858, middle_intermediate_joint: 0.224179, ring_intermediate_joint: 0.238651,
  pinky_intermediate_joint: 0.397574}
contacts:
- link: index_proximal
  point: [-0.006655, 0.028025, -0.011405]
  normal: [-0.911888, 0.098215, -0.398515]
- link: index_intermediate
  point: [-0.004198, 0.021263, -0.008621]
  normal: [-0.866331, -0.052616, -0.496692]
- link: middle_proximal
  point: [-0.008115, 0.019497, -0.009834]
  normal: [-0.986302, 0.143128, -0.081989]
- link: middle_intermediate
  point: [-0.004374, 0.009675, -0.006212]
  normal: [-0.987089, -0.057397, -0.149536]
- link: ring_proximal
  point: [-0.00794, 0.020506, -0.001887]
  normal: [-0.977368, 0.131343, 0.165836]
- link: ring_intermediate
  point: [-0.004267, 0.011111, -0.003442]
  normal: [-0.980091, -0.058312, 0.189795]
- link: pinky_proximal
  point: [-0.006363, 0.029783, -0.000375]
  normal: [-0.854439, 0.082261, 0.512998]
- link: pinky_intermediate
  point: [-0.003293, 0.023146, -0.000925]
  normal: [-0.85378, -0.031499, 0.51968]
- link: thumb_distal
  point: [0.002901, 0.008405, -0.001712]
  normal: [-0.568052, 0.708874, 0.418109]
- link: thumb_intermediate
  point: [0.01006, 0.011133, -0.002206]
  normal: [-0.328105, 0.829986, 0.451076]
- link: hand_base_link
  point: [-0.0161, -0.1281, 0.001743]
  normal: [-0.707084, -0.70713, 0.0]
n_evo: 0
notes: palm, both links of the four fingers and the thumb round a virtual sphere of radius 5 cm; shaped on the 6
  actuated joints, coupled joints from the mimic equalities
