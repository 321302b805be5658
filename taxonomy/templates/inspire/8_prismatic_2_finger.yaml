# Authored by tools/templates/author_inspire.py; review with `dexonomy templates check`.
schema_version: 1
hand: inspire
type: 8_prismatic_2_finger
joint_units: rad
joints: {thumb_proximal_yaw_joint: 1.307999, thumb_proximal_pitch_joint: 0.262664, index_proximal_joint: 0.640269,
  middle_proximal_joint: 0.644174, ring_proximal_joint: 1.4, pinky_proximal_joint: 1.4, thumb_intermediate_joint: 0.350394,
  thumb_distal_joint: 0.175197, index_intermediate_joint: 0.63579, middle_intermediate_joint: 0.639945, ring_intermediate_joint: 1.444136,
  pinky_intermediate_joint: 1.444136}
contacts:
- link: index_intermediate
  point: [-0.005702, 0.032785, -0.00499]
  normal: [-0.997799, -0.059136, 0.029995]
- link: middle_intermediate
  point: [-0.0058, 0.032862, -0.005034]
  normal: [-0.9981, -0.057639, -0.021757]
- link: thumb_distal
  point: [0.012394, 0.014611, -0.002855]
  normal: [-0.3099, 0.924552, 0.221734]
n_evo: 0
notes: index and middle pads opposed by the thumb pad across a virtual bar of radius 1.5 cm; ring and little curled;
  shaped on the 6 actuated joints, coupled joints from the mimic equalities
