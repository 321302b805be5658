# Authored by tools/templates/author_inspire.py; review with `dexonomy templates check`.
schema_version: 1
hand: inspire
type: 1_large_diameter
joint_units: rad
joints: {thumb_proximal_yaw_joint: 1.307999, thumb_proximal_pitch_joint: 0.144561, index_proximal_joint: 0.449215,
  middle_proximal_joint: 0.455819, ring_proximal_joint: 0.449616, pinky_proximal_joint: 0.42846, thumb_intermediate_joint: 0.192845,
  thumb_distal_joint: 0.096422, index_intermediate_joint: 0.43251, middle_intermediate_joint: 0.439537, ring_intermediate_joint: 0.432937,
  pinky_intermediate_joint: 0.410427}
contacts:
- link: index_proximal
  point: [-0.008177, 0.019616, -0.005991]
  normal: [-0.988187, 0.153251, 2.0e-06]
- link: index_intermediate
  point: [-0.004503, 0.012544, -0.00499]
  normal: [-0.998109, -0.059154, 0.016733]
- link: middle_proximal
  point: [-0.008183, 0.019574, -0.0061]
  normal: [-0.988187, 0.153251, 2.0e-06]
- link: middle_intermediate
  point: [-0.004636, 0.012778, -0.005241]
  normal: [-0.9981, -0.057639, -0.021757]
- link: ring_proximal
  point: [-0.00815, 0.019786, -0.006255]
  normal: [-0.988187, 0.153251, 2.0e-06]
- link: ring_intermediate
  point: [-0.004514, 0.012766, -0.005025]
  normal: [-0.996954, -0.059116, -0.050882]
- link: pinky_proximal
  point: [-0.008071, 0.020296, -0.006278]
  normal: [-0.988187, 0.153251, 2.0e-06]
- link: pinky_intermediate
  point: [-0.003931, 0.011508, -0.005913]
  normal: [-0.99728, -0.031903, -0.066442]
- link: thumb_distal
  point: [0.001753, 0.007932, -0.002853]
  normal: [-0.6171, 0.779106, 0.110368]
- link: thumb_intermediate
  point: [0.009094, 0.011312, -0.003956]
  normal: [-0.355708, 0.922578, 0.149401]
- link: hand_base_link
  point: [-0.0161, -0.1281, 0.0032]
  normal: [-0.707075, -0.707139, 0.0]
n_evo: 0
notes: palm, both links of the four fingers and the thumb round a virtual cylinder of radius 3.5 cm; shaped on the
  6 actuated joints, coupled joints from the mimic equalities
