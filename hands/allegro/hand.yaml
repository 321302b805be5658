# Wonik Allegro hand (right), from MuJoCo Menagerie. See README.md for provenance and licence.
schema_version: 1
name: allegro
description: Wonik Robotics Allegro Hand V3 (right), 16 DoF, MuJoCo Menagerie wonik_allegro.
model: {menagerie: wonik_allegro, entry: right_hand}
root_body: palm
fingers:
  - {name: index, links: [ff_tip, ff_distal, ff_medial, ff_proximal, ff_base], tip_link: ff_tip}
  - {name: middle, links: [mf_tip, mf_distal, mf_medial, mf_proximal, mf_base], tip_link: mf_tip}
  - {name: ring, links: [rf_tip, rf_distal, rf_medial, rf_proximal, rf_base], tip_link: rf_tip}
  - {name: thumb, links: [th_tip, th_distal, th_medial, th_proximal, th_base], tip_link: th_tip}
palm_links: [palm]
# No non-adjacent pair of links overlaps in 400 uniform random joint samples.
collision:
  exclude_pairs: []
# Menagerie's Allegro has no rotor inertia (armature 0; Shadow's model has 2e-4 kg m2): the
# onboarding rule of `dexonomy add-hand` (dexonomy_core.hand.onboard) applies. Its damping 0.1 stays.
joint_dynamics: {armature: 0.0002}
# DexGraspBench's file is Menagerie's with kp 5: no armature, no force limit.
variants:
  dexgraspbench: {joint_dynamics: {}, actuators: {kp: 5.0, forcerange: null}}

# --- geometry, derived from the collision geoms by dexonomy_core.hand.checks.suggest_geometry (see README.md)
# Root frame: out of the palm (outward normal of the palm surface at its centre).
palm_normal: [1, 0, 0]
# Root frame, metres: 3 cm in front of the palm surface centre.
grasp_centre: [0.0411, 0, -0.0475]
# Link frames, metres; on the collision surface, normal pointing out of the hand.
keypoints:
  - {name: palm_centre, link: palm, point: [0.0111, 0, -0.0475], normal: [1, 0, 0]}
  - {name: palm_distal, link: palm, point: [0.0111, 0, -0.0225], normal: [1, 0, 0]}
  - {name: palm_proximal, link: palm, point: [0.0111, 0, -0.0725], normal: [1, 0, 0]}
  - {name: palm_radial, link: palm, point: [0.0111, 0.02, -0.0475], normal: [1, 0, 0]}
  - {name: palm_ulnar, link: palm, point: [0.0111, -0.02, -0.0475], normal: [1, 0, 0]}
  - {name: ff_tip_pad, link: ff_tip, point: [0.012, 0, 0.0222], normal: [1, 0, 0]}
  - {name: ff_tip_tip, link: ff_tip, point: [0.0119, 0, 0.0309], normal: [0.988, 0, 0.1546]}
  - {name: ff_distal_pad, link: ff_distal, point: [0.0098, 0, 0.008], normal: [1, 0, 0]}
  - {name: ff_medial_pad, link: ff_medial, point: [0.0098, 0, 0.0192], normal: [1, 0, 0]}
  - {name: ff_proximal_pad, link: ff_proximal, point: [0.0098, 0, 0.027], normal: [1, 0, 0]}
  - {name: ff_base_pad, link: ff_base, point: [0.0098, 0, 0.0082], normal: [1, 0, 0]}
  - {name: mf_tip_pad, link: mf_tip, point: [0.012, 0, 0.0222], normal: [1, 0, 0]}
  - {name: mf_tip_tip, link: mf_tip, point: [0.0119, 0, 0.0309], normal: [0.988, 0, 0.1546]}
  - {name: mf_distal_pad, link: mf_distal, point: [0.0098, 0, 0.008], normal: [1, 0, 0]}
  - {name: mf_medial_pad, link: mf_medial, point: [0.0098, 0, 0.0192], normal: [1, 0, 0]}
  - {name: mf_proximal_pad, link: mf_proximal, point: [0.0098, 0, 0.027], normal: [1, 0, 0]}
  - {name: mf_base_pad, link: mf_base, point: [0.0098, 0, 0.0082], normal: [1, 0, 0]}
  - {name: rf_tip_pad, link: rf_tip, point: [0.012, 0, 0.0222], normal: [1, 0, 0]}
  - {name: rf_tip_tip, link: rf_tip, point: [0.0119, 0, 0.0309], normal: [0.988, 0, 0.1546]}
  - {name: rf_distal_pad, link: rf_distal, point: [0.0098, 0, 0.008], normal: [1, 0, 0]}
  - {name: rf_medial_pad, link: rf_medial, point: [0.0098, 0, 0.0192], normal: [1, 0, 0]}
  - {name: rf_proximal_pad, link: rf_proximal, point: [0.0098, 0, 0.027], normal: [1, 0, 0]}
  - {name: rf_base_pad, link: rf_base, point: [0.0098, 0, 0.0082], normal: [1, 0, 0]}
  - {name: th_tip_pad, link: th_tip, point: [0.0048, 0.011, 0.0378], normal: [0.4015, 0.9158, 0]}
  - {name: th_tip_tip, link: th_tip, point: [0.0046, 0.0105, 0.0465], normal: [0.3843, 0.8764, 0.2903]}
  - {name: th_distal_pad, link: th_distal, point: [0.006, 0.0137, 0.0157], normal: [0, 1, 0]}
  - {name: th_medial_pad, link: th_medial, point: [0.006, 0.0137, 0.0257], normal: [0, 1, 0]}
  - {name: th_proximal_pad, link: th_proximal, point: [0.0031, 0, 0], normal: [0, 0, -1]}
  - {name: th_base_pad, link: th_base, point: [-0.0129, 0.026, 0.0146], normal: [0, 1, 0]}
# Link frames, metres: each collision geom's long axis, inset by half its inradius;
# the fingertip links keep only the proximal half. The proximal and medial boxes (19.6 x 27.6 mm
# across) also carry three lines 4.9 mm (half the inradius) inside the pad face and both sides
# (docs/decisions/0005-hand-description-choices.md).
skeleton:
  palm:
    - [[-0.0093, -0.0463, -0.0475], [-0.0093, 0.0463, -0.0475]]
    # a grid 4 mm behind the palm's front face, so the palm cannot sink deep into an object
    # unseen by the alignment's skeleton filter (the centre segment alone sits 2 cm back)
    - [[0.0071, -0.045, -0.09], [0.0071, -0.045, -0.005]]
    - [[0.0071, 0, -0.09], [0.0071, 0, -0.005]]
    - [[0.0071, 0.045, -0.09], [0.0071, 0.045, -0.005]]
    - [[0.0071, -0.052, -0.085], [0.0071, 0.052, -0.085]]
    - [[0.0071, -0.052, -0.0475], [0.0071, 0.052, -0.0475]]
    - [[0.0071, -0.052, -0.01], [0.0071, 0.052, -0.01]]
  ff_tip:
    - [[0, 0, 0.003], [0, 0, 0.019]]
  ff_distal:
    - [[0, -0.0097, 0.008], [0, 0.0097, 0.008]]
  ff_medial:
    - [[0, 0, 0.0049], [0, 0, 0.0335]]
    - [[0, 0.0089, 0.0049], [0, 0.0089, 0.0335]]
    - [[0, -0.0089, 0.0049], [0, -0.0089, 0.0335]]
    - [[0.0049, 0, 0.0049], [0.0049, 0, 0.0335]]
  ff_proximal:
    - [[0, 0, 0.0049], [0, 0, 0.0491]]
    - [[0, 0.0089, 0.0049], [0, 0.0089, 0.0491]]
    - [[0, -0.0089, 0.0049], [0, -0.0089, 0.0491]]
    - [[0.0049, 0, 0.0049], [0.0049, 0, 0.0491]]
  ff_base:
    - [[0, -0.0096, 0.0082], [0, 0.0096, 0.0082]]
  mf_tip:
    - [[0, 0, 0.003], [0, 0, 0.019]]
  mf_distal:
    - [[0, -0.0097, 0.008], [0, 0.0097, 0.008]]
  mf_medial:
    - [[0, 0, 0.0049], [0, 0, 0.0335]]
    - [[0, 0.0089, 0.0049], [0, 0.0089, 0.0335]]
    - [[0, -0.0089, 0.0049], [0, -0.0089, 0.0335]]
    - [[0.0049, 0, 0.0049], [0.0049, 0, 0.0335]]
  mf_proximal:
    - [[0, 0, 0.0049], [0, 0, 0.0491]]
    - [[0, 0.0089, 0.0049], [0, 0.0089, 0.0491]]
    - [[0, -0.0089, 0.0049], [0, -0.0089, 0.0491]]
    - [[0.0049, 0, 0.0049], [0.0049, 0, 0.0491]]
  mf_base:
    - [[0, -0.0096, 0.0082], [0, 0.0096, 0.0082]]
  rf_tip:
    - [[0, 0, 0.003], [0, 0, 0.019]]
  rf_distal:
    - [[0, -0.0097, 0.008], [0, 0.0097, 0.008]]
  rf_medial:
    - [[0, 0, 0.0049], [0, 0, 0.0335]]
    - [[0, 0.0089, 0.0049], [0, 0.0089, 0.0335]]
    - [[0, -0.0089, 0.0049], [0, -0.0089, 0.0335]]
    - [[0.0049, 0, 0.0049], [0.0049, 0, 0.0335]]
  rf_proximal:
    - [[0, 0, 0.0049], [0, 0, 0.0491]]
    - [[0, 0.0089, 0.0049], [0, 0.0089, 0.0491]]
    - [[0, -0.0089, 0.0049], [0, -0.0089, 0.0491]]
    - [[0.0049, 0, 0.0049], [0.0049, 0, 0.0491]]
  rf_base:
    - [[0, -0.0096, 0.0082], [0, 0.0096, 0.0082]]
  th_tip:
    - [[0, 0, 0.021], [0, 0, 0.035]]
  th_distal:
    - [[0, 0, 0.0049], [0, 0, 0.0265]]
  th_medial:
    - [[0, 0, 0.0049], [0, 0, 0.0465]]
    - [[0, 0.0089, 0.0049], [0, 0.0089, 0.0465]]
    - [[0, -0.0089, 0.0049], [0, -0.0089, 0.0465]]
    - [[0.0049, 0, 0.0049], [0.0049, 0, 0.0465]]
  th_proximal:
    - [[0, -0.0093, 0.0088], [0, 0.0093, 0.0088]]
  th_base:
    - [[-0.0179, 0.009, 0.0003], [-0.0179, 0.009, 0.0288]]
