# Inspire RH56 dexterous hand (right), from the dex-urdf project (MIT). See README.md.
schema_version: 1
name: inspire
description: Inspire hand (right), 12 joints (6 actuated, 6 mimic couplings as equality constraints), dex-urdf.
model:
  fusestatic: false
  asset:
    folder: dex-urdf/inspire_hand
    file: inspire_hand_right.urdf
    url: https://raw.githubusercontent.com/dexsuite/dex-urdf/93505db/robots/hands/inspire_hand
    commit: 93505db
    license: MIT
    files:
      inspire_hand_right.urdf: bfc377800d1913a36d4bf4693ffce0003f8a2555bf2a803b9a02c1f24b055769
      LICENSE.txt: 85d27de711aaad343c2c8b9be4712391a4ed3e5c7b3d2cd14c8af399b91a923c
      meshes/collision/right_index_intermediate.obj: dd53ff65ae730edafd9ff80a90615c50576a0dd0acd228b2c0bdb03271fed417
      meshes/collision/right_index_proximal.obj: b03fd612bc35f229d7d567801165f2bfa241a8fc3ed6ef00e8c8fd4e143f222d
      meshes/collision/right_middle_intermediate.obj: cdd6b0035d17b2ae8ca908b743ab85da74aa0415b30ea911bd4c5be376a91ca0
      meshes/collision/right_pinky_intermediate.obj: 34f210b27d682ac50aaed9632b8cc6d09fddb6c08fa7d0d25428eeaa2b3441be
      meshes/collision/right_thumb_distal.obj: 45fda90356a618728e33db7f5077b591b3aa778ada8395e5ee2d68080ab16a3d
      meshes/collision/right_thumb_intermediate.obj: c8779b10337cca5477abc35f3287f6f5d07fbe58933a43738ebd1d1e297c560d
      meshes/collision/right_thumb_proximal.obj: e58d05f48e5a5bb72b14fe16e516e5c6d779da9722d58704765c5ca715bbfa10
      meshes/collision/right_thumb_proximal_base.obj: 058319b2f7fb81b67e34f442171c7672a9b953652e80f263edb4b12968ddb2f5
root_body: hand_base_link
actuators:
  add: [thumb_proximal_yaw_joint, thumb_proximal_pitch_joint, index_proximal_joint, middle_proximal_joint, ring_proximal_joint, pinky_proximal_joint]
fingers:
  - {name: thumb, links: [thumb_distal, thumb_intermediate, thumb_proximal, thumb_proximal_base], tip_link: thumb_distal}
  - {name: index, links: [index_intermediate, index_proximal], tip_link: index_intermediate}
  - {name: middle, links: [middle_intermediate, middle_proximal], tip_link: middle_intermediate}
  - {name: ring, links: [ring_intermediate, ring_proximal], tip_link: ring_intermediate}
  - {name: little, links: [pinky_intermediate, pinky_proximal], tip_link: pinky_intermediate}
palm_links: [hand_base_link]
# The URDF has no rotor inertia or damping: Shadow's Menagerie values are used
# (docs/decisions/0005-hand-description-choices.md).
joint_dynamics: {armature: 0.0002, damping: 0.05}
# The thumb's proximal link overlaps the palm box in 94 % of uniform random joint samples
# (and at q = 0): a modelling overlap, not a collision.
collision:
  exclude_pairs:
    - [hand_base_link, thumb_proximal]

# --- geometry, derived from the collision geoms by dexonomy_core.hand.checks.suggest_geometry (see README.md)
# Root frame: out of the palm (outward normal of the palm surface at its centre).
palm_normal: [-1, 0, 0]
# Root frame, metres: 3 cm in front of the palm surface centre.
grasp_centre: [-0.0528, -0.0665, 0]
# Link frames, metres; on the collision surface, normal pointing out of the hand.
keypoints:
  - {name: palm_centre, link: hand_base_link, point: [-0.0228, -0.0665, 0], normal: [-1, 0, 0]}
  - {name: palm_distal, link: hand_base_link, point: [-0.0161, -0.0913, 0.0032], normal: [-1, 0, 0]}
  - {name: palm_proximal, link: hand_base_link, point: [-0.0228, -0.0417, -0.0032], normal: [-1, 0, 0]}
  - {name: palm_radial, link: hand_base_link, point: [-0.0228, -0.069, -0.0198], normal: [-1, 0, 0]}
  - {name: palm_ulnar, link: hand_base_link, point: [-0.0228, -0.0639, 0.0199], normal: [-1, 0, 0]}
  - {name: thumb_distal_pad, link: thumb_distal, point: [0.007, 0.0094, 0.0003], normal: [-0.2119, 0.3834, 0.8989]}
  - {name: thumb_distal_tip, link: thumb_distal, point: [0.0109, 0.0122, -0.0002], normal: [-0.1618, 0.4641, 0.8709]}
  - {name: thumb_intermediate_pad, link: thumb_intermediate, point: [0.0043, 0.0029, 0.0009], normal: [0.0066, 0.0331, 0.9994]}
  - {name: thumb_proximal_pad, link: thumb_proximal, point: [0.0235, 0.0177, 0.0014], normal: [-0.0302, 0.0191, 0.9994]}
  - {name: thumb_proximal_base_pad, link: thumb_proximal_base, point: [-0.0005, 0.0051, -0.0066], normal: [0.2792, 0.9602, 0]}
  - {name: index_intermediate_pad, link: index_intermediate, point: [-0.0051, 0.0232, -0.005], normal: [-0.9981, -0.0592, -0.0175]}
  - {name: index_intermediate_tip, link: index_intermediate, point: [-0.0052, 0.0249, -0.005], normal: [-0.9981, -0.0592, -0.0149]}
  - {name: index_proximal_pad, link: index_proximal, point: [-0.0093, 0.0123, -0.0061], normal: [-0.9882, 0.1533, 0]}
  - {name: middle_intermediate_pad, link: middle_intermediate, point: [-0.0054, 0.0261, -0.005], normal: [-0.9982, -0.058, 0.0138]}
  - {name: middle_intermediate_tip, link: middle_intermediate, point: [-0.0055, 0.0282, -0.005], normal: [-0.9982, -0.058, 0.0138]}
  - {name: middle_proximal_pad, link: middle_proximal, point: [-0.0093, 0.0123, -0.0061], normal: [-0.9882, 0.1533, 0]}
  - {name: ring_intermediate_pad, link: ring_intermediate, point: [-0.0051, 0.0232, -0.005], normal: [-0.9981, -0.0592, -0.0175]}
  - {name: ring_intermediate_tip, link: ring_intermediate, point: [-0.0052, 0.0249, -0.005], normal: [-0.9981, -0.0592, -0.0149]}
  - {name: ring_proximal_pad, link: ring_proximal, point: [-0.0093, 0.0123, -0.0061], normal: [-0.9882, 0.1533, 0]}
  - {name: pinky_intermediate_pad, link: pinky_intermediate, point: [-0.0042, 0.0188, -0.005], normal: [-0.9995, -0.0321, 0]}
  - {name: pinky_intermediate_tip, link: pinky_intermediate, point: [-0.0043, 0.0211, -0.005], normal: [-0.9995, -0.0321, 0]}
  - {name: pinky_proximal_pad, link: pinky_proximal, point: [-0.0093, 0.0123, -0.0061], normal: [-0.9882, 0.1533, 0]}
# Link frames, metres: each collision geom's long axis, inset by half its inradius;
# the fingertip links keep only the proximal half.
skeleton:
  hand_base_link:
    - [[0, -0.0067, -0], [0, -0.0205, 0]]
    - [[-0.0032, -0.038, -0.0236], [-0.0032, -0.038, 0.0236]]
    - [[-0.0032, -0.0682, -0.0309], [-0.0032, -0.0682, 0.0309]]
    - [[0, -0.1081, -0.0326], [0, -0.1081, 0.0326]]
    - [[-0.0056, -0.134, 0.0309], [0.0024, -0.134, 0.0309]]
    - [[-0.0056, -0.134, 0.0118], [0.0024, -0.134, 0.0118]]
    - [[-0.0056, -0.134, -0.007], [0.0024, -0.134, -0.007]]
    - [[-0.0056, -0.134, -0.0262], [0.0024, -0.134, -0.0262]]
  thumb_distal:
    - [[-0.0004, -0.0033, -0.0063], [0.0084, 0.0044, -0.0061]]
  thumb_intermediate:
    - [[-0.0026, -0.0125, -0.0072], [0.0201, 0.0089, -0.0073]]
  thumb_proximal:
    - [[0.0496, 0.0285, -0.0082], [0.0006, 0.0001, -0.0059]]
  thumb_proximal_base:
    - [[-0.0098, 0.0052, -0.0038], [0.0039, -0.0026, -0.0104]]
  index_intermediate:
    - [[0.0052, -0.0034, -0.005], [0.0019, 0.0195, -0.005]]
  index_proximal:
    - [[0.0037, -0.006, -0.0061], [0.0023, 0.0316, -0.006]]
  middle_intermediate:
    - [[0.0065, -0.0006, -0.0051], [0.0024, 0.0227, -0.0051]]
  middle_proximal:
    - [[0.0037, -0.006, -0.0061], [0.0023, 0.0316, -0.006]]
  ring_intermediate:
    - [[0.0052, -0.0034, -0.005], [0.0019, 0.0195, -0.005]]
  ring_proximal:
    - [[0.0037, -0.006, -0.0061], [0.0023, 0.0316, -0.006]]
  pinky_intermediate:
    - [[0.0051, -0.003, -0.005], [0.0026, 0.0158, -0.005]]
  pinky_proximal:
    - [[0.0037, -0.006, -0.0061], [0.0023, 0.0316, -0.006]]
