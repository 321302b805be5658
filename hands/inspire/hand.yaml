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
palm_normal: [0, 0, -1]
grasp_centre: [0.0, -0.1, -0.05]
actuators:
  add: [thumb_proximal_yaw_joint, thumb_proximal_pitch_joint, index_proximal_joint, middle_proximal_joint, ring_proximal_joint, pinky_proximal_joint]
fingers:
  - {name: thumb, links: [thumb_tip, thumb_distal, thumb_intermediate, thumb_proximal, thumb_proximal_base], tip_link: thumb_distal}
  - {name: index, links: [index_tip, index_intermediate, index_proximal], tip_link: index_intermediate}
  - {name: middle, links: [middle_tip, middle_intermediate, middle_proximal], tip_link: middle_intermediate}
  - {name: ring, links: [ring_tip, ring_intermediate, ring_proximal], tip_link: ring_intermediate}
  - {name: little, links: [pinky_tip, pinky_intermediate, pinky_proximal], tip_link: pinky_intermediate}
palm_links: [hand_base_link]
