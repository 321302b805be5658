# Authored by tools/templates/author_inspire.py; review with `dexonomy templates check`.
schema_version: 1
hand: inspire
type: 26_sphere_4_finger
joint_units: rad
joints: {thumb_proximal_yaw_joint: 1.270263, thumb_proximal_pitch_joint: 0.121494, index_proximal_joint: 0.533442,
  middle_proximal_joint: 0.407244, ring_proximal_joint: 0.423651, pinky_proximal_joint: 0.591638, thumb_intermediate_joint: 0.162073,
  thumb_distal_joint: 0.081037, index_intermediate_joint: 0.522127, middle_intermediate_joint: 0.387854, ring_intermediate_joint: 0.40531,
  pinky_intermediate_joint: 0.584047}
contacts:
- link: middle_proximal
  point: [-0.008, 0.02023, -0.00993]
  normal: [-0.986284, 0.143126, -0.082215]
- link: middle_intermediate
  point: [-0.004602, 0.013565, -0.0062]
  normal: [-0.987089, -0.057397, -0.149536]
- link: ring_proximal
  point: [-0.007808, 0.021363, -0.001785]
  normal: [-0.977367, 0.131343, 0.165837]
- link: ring_intermediate
  point: [-0.004285, 0.014848, -0.002551]
  normal: [-0.971657, -0.058242, 0.22911]
- link: index_intermediate
  point: [-0.004093, 0.02203, -0.008884]
  normal: [-0.816138, -0.053886, -0.57534]
- link: pinky_intermediate
  point: [-0.002904, 0.024528, -0.000379]
  normal: [-0.734353, -0.039649, 0.677609]
- link: thumb_distal
  point: [0.002949, 0.00844, -0.001706]
  normal: [-0.568052, 0.708874, 0.418109]
- link: thumb_intermediate
  point: [0.010848, 0.011438, -0.002194]
  normal: [-0.328105, 0.829986, 0.451077]
- link: hand_base_link
  point: [-0.0161, -0.1281, 0.000942]
  normal: [-0.707079, -0.707135, 0.0]
n_evo: 0
notes: palm, both links of middle and ring, the distal links of index and little (the fingers cannot spread) and
  the thumb round a virtual sphere of radius 4 cm; shaped on the 6 actuated joints, coupled joints from the mimic
  equalities
