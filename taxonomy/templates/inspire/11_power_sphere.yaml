# Authored by tools/templates/author_inspire.py; review with `dexonomy templates check`.
schema_version: 1
hand: inspire
type: 11_power_sphere
joint_units: rad
joints: {thumb_proximal_yaw_joint: 1.221329, thumb_proximal_pitch_joint: 0.036024, index_proximal_joint: 0.373267,
  middle_proximal_joint: 0.245032, ring_proximal_joint: 0.259902, pinky_proximal_joint: 0.412551, thumb_intermediate_joint: 0.048056,
  thumb_distal_joint: 0.024028, index_intermediate_joint: 0.351703, middle_intermediate_joint: 0.215261, ring_intermediate_joint: 0.231083,
  pinky_intermediate_joint: 0.3935}
contacts:
- link: index_proximal
  point: [-0.00665, 0.028064, -0.011408]
  normal: [-0.911888, 0.098215, -0.398515]
- link: index_intermediate
  point: [-0.004223, 0.020975, -0.008545]
  normal: [-0.866331, -0.052616, -0.496692]
- link: middle_proximal
  point: [-0.008132, 0.019385, -0.009819]
  normal: [-0.986302, 0.143128, -0.081989]
- link: middle_intermediate
  point: [-0.00434, 0.009091, -0.006214]
  normal: [-0.987089, -0.057397, -0.149536]
- link: ring_proximal
  point: [-0.007943, 0.020487, -0.00189]
  normal: [-0.977368, 0.131343, 0.165836]
- link: ring_intermediate
  point: [-0.00424, 0.01066, -0.003442]
  normal: [-0.980091, -0.058312, 0.189795]
- link: pinky_proximal
  point: [-0.006345, 0.029925, -0.000368]
  normal: [-0.854439, 0.082261, 0.512998]
- link: pinky_intermediate
  point: [-0.003292, 0.023022, -0.000932]
  normal: [-0.85378, -0.031499, 0.51968]
- link: thumb_distal
  point: [0.002683, 0.008246, -0.001739]
  normal: [-0.568052, 0.708874, 0.418109]
- link: thumb_intermediate
  point: [0.009944, 0.011103, -0.00224]
  normal: [-0.335869, 0.851996, 0.401614]
n_evo: 0
notes: both links of the four fingers and the thumb round a virtual sphere of radius 5 cm close to the palm; shaped
  on the 6 actuated joints, coupled joints from the mimic equalities
