# Authored by tools/templates/author_inspire.py; review with `dexonomy templates check`.
schema_version: 1
hand: inspire
type: 13_precision_sphere
joint_units: rad
joints: {thumb_proximal_yaw_joint: 1.307999, thumb_proximal_pitch_joint: 0.240838, index_proximal_joint: 0.354666,
  middle_proximal_joint: 0.215657, ring_proximal_joint: 0.256321, pinky_proximal_joint: 0.509176, thumb_intermediate_joint: 0.321277,
  thumb_distal_joint: 0.160639, index_intermediate_joint: 0.331911, middle_intermediate_joint: 0.184007, ring_intermediate_joint: 0.227273,
  pinky_intermediate_joint: 0.496308}
contacts:
- link: index_intermediate
  point: [-0.004002, 0.019612, -0.008787]
  normal: [-0.816138, -0.053885, -0.575339]
- link: middle_intermediate
  point: [-0.004447, 0.010919, -0.006208]
  normal: [-0.987089, -0.057397, -0.149536]
- link: ring_intermediate
  point: [-0.004049, 0.013618, -0.00201]
  normal: [-0.941891, -0.054187, 0.33152]
- link: pinky_intermediate
  point: [-0.002064, 0.025023, 0.000302]
  normal: [-0.525325, -0.037975, 0.850054]
- link: thumb_distal
  point: [0.013642, 0.014641, -0.00197]
  normal: [-0.206866, 0.858854, 0.468589]
n_evo: 0
notes: the four finger pads and the thumb pad on a virtual sphere of radius 3.5 cm; shaped on the 6 actuated joints,
  coupled joints from the mimic equalities
