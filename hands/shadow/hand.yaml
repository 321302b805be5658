# Shadow Dexterous Hand E3M5 (right), from MuJoCo Menagerie. See README.md.
schema_version: 1
name: shadow
description: Shadow Dexterous Hand (right), wrist joints locked, 22 DoF, MuJoCo Menagerie shadow_hand.
model: {menagerie: shadow_hand, entry: right_hand}
root_body: rh_palm
locked_joints: [rh_WRJ2, rh_WRJ1]
fingers:
  - {name: index, links: [rh_ffdistal, rh_ffmiddle, rh_ffproximal, rh_ffknuckle], tip_link: rh_ffdistal}
  - {name: middle, links: [rh_mfdistal, rh_mfmiddle, rh_mfproximal, rh_mfknuckle], tip_link: rh_mfdistal}
  - {name: ring, links: [rh_rfdistal, rh_rfmiddle, rh_rfproximal, rh_rfknuckle], tip_link: rh_rfdistal}
  - {name: little, links: [rh_lfdistal, rh_lfmiddle, rh_lfproximal, rh_lfknuckle, rh_lfmetacarpal], tip_link: rh_lfdistal}
  - {name: thumb, links: [rh_thdistal, rh_thmiddle, rh_thhub, rh_thproximal, rh_thbase], tip_link: rh_thdistal}
palm_links: [rh_palm]
# DexGraspBench loads its own Shadow file (forearm and wrist removed, rh_palm under <worldbody>).
root_frames:
  dexgraspbench: {pos: [0, 0, 0.034], quat: [1, 0, 0, 0]}
# DexGraspBench's file keeps Menagerie's tendon actuators (J1 + J2 of each finger on one), as
# does this description; its variant only names DexGraspBench's gains.
variants:
  dexgraspbench: {actuators: {kp: 5.0, forcerange: [-3, 3]}}
# Grandparent pairs that overlap at the knuckles in 9-12 % of uniform random joint samples, and
# Menagerie's own thumb exclusion; parent-child pairs are always skipped.
collision:
  exclude_pairs:
    - [rh_palm, rh_ffproximal]
    - [rh_palm, rh_mfproximal]
    - [rh_palm, rh_rfproximal]
    - [rh_palm, rh_lfknuckle]
    - [rh_lfmetacarpal, rh_lfproximal]
    - [rh_thproximal, rh_thmiddle]

# --- geometry, derived from the collision geoms by dexonomy_core.hand.checks.suggest_geometry (see README.md)
# Root frame: out of the palm (outward normal of the palm surface at its centre).
palm_normal: [0, -1, 0]
# Root frame, metres: 3 cm in front of the palm surface centre.
grasp_centre: [0.0037, -0.042, 0.0335]
# Link frames, metres; on the collision surface, normal pointing out of the hand.
keypoints:
  - {name: palm_centre, link: rh_palm, point: [0.0037, -0.012, 0.0335], normal: [0, -1, 0]}
  - {name: palm_distal, link: rh_palm, point: [0.0038, -0.012, 0.0585], normal: [0, -1, 0]}
  - {name: palm_proximal, link: rh_palm, point: [0.0037, -0.0132, 0.0085], normal: [-0.4618, -0.887, 0]}
  - {name: palm_ulnar, link: rh_palm, point: [-0.0163, -0.012, 0.0335], normal: [0, -1, 0]}
  - {name: rh_ffdistal_pad, link: rh_ffdistal, point: [0.0002, -0.0061, 0.022], normal: [0.0001, -0.9767, 0.2146]}
  - {name: rh_ffdistal_tip, link: rh_ffdistal, point: [0.0001, -0.0053, 0.0252], normal: [0, -0.9685, 0.2491]}
  - {name: rh_ffmiddle_pad, link: rh_ffmiddle, point: [0, -0.009, 0.0125], normal: [0, -1, 0]}
  - {name: rh_ffproximal_pad, link: rh_ffproximal, point: [0, -0.009, 0.025], normal: [0, -1, 0]}
  - {name: rh_ffknuckle_pad, link: rh_ffknuckle, point: [0, -0.009, 0], normal: [0, -1, 0]}
  - {name: rh_mfdistal_pad, link: rh_mfdistal, point: [0.0002, -0.0061, 0.022], normal: [0.0001, -0.9767, 0.2146]}
  - {name: rh_mfdistal_tip, link: rh_mfdistal, point: [0.0001, -0.0053, 0.0252], normal: [0, -0.9685, 0.2491]}
  - {name: rh_mfmiddle_pad, link: rh_mfmiddle, point: [0, -0.009, 0.0125], normal: [0, -1, 0]}
  - {name: rh_mfproximal_pad, link: rh_mfproximal, point: [0, -0.009, 0.025], normal: [0, -1, 0]}
  - {name: rh_mfknuckle_pad, link: rh_mfknuckle, point: [0, -0.009, 0], normal: [0, -1, 0]}
  - {name: rh_rfdistal_pad, link: rh_rfdistal, point: [0.0002, -0.0061, 0.022], normal: [0.0001, -0.9767, 0.2146]}
  - {name: rh_rfdistal_tip, link: rh_rfdistal, point: [0.0001, -0.0053, 0.0252], normal: [0, -0.9685, 0.2491]}
  - {name: rh_rfmiddle_pad, link: rh_rfmiddle, point: [0, -0.009, 0.0125], normal: [0, -1, 0]}
  - {name: rh_rfproximal_pad, link: rh_rfproximal, point: [0, -0.009, 0.025], normal: [0, -1, 0]}
  - {name: rh_rfknuckle_pad, link: rh_rfknuckle, point: [0, -0.009, 0], normal: [0, -1, 0]}
  - {name: rh_lfdistal_pad, link: rh_lfdistal, point: [0.0002, -0.0061, 0.022], normal: [0.0001, -0.9767, 0.2146]}
  - {name: rh_lfdistal_tip, link: rh_lfdistal, point: [0.0001, -0.0053, 0.0252], normal: [0, -0.9685, 0.2491]}
  - {name: rh_lfmiddle_pad, link: rh_lfmiddle, point: [0, -0.009, 0.0125], normal: [0, -1, 0]}
  - {name: rh_lfproximal_pad, link: rh_lfproximal, point: [0, -0.009, 0.025], normal: [0, -1, 0]}
  - {name: rh_lfknuckle_pad, link: rh_lfknuckle, point: [0, -0.009, 0], normal: [0, -1, 0]}
  - {name: rh_lfmetacarpal_pad, link: rh_lfmetacarpal, point: [0.002, -0.012, 0.033], normal: [0, -1, 0]}
  - {name: rh_thdistal_pad, link: rh_thdistal, point: [0.0093, -0.0018, 0.024], normal: [0.9387, -0.3018, 0.1664]}
  - {name: rh_thdistal_tip, link: rh_thdistal, point: [0.0079, -0.0005, 0.0305], normal: [0.7857, -0.3293, 0.5236]}
  - {name: rh_thmiddle_pad, link: rh_thmiddle, point: [-0.0053, -0.0072, 0.012], normal: [-0.5928, -0.8054, 0]}
  - {name: rh_thhub_pad, link: rh_thhub, point: [-0.0065, -0.0089, 0], normal: [-0.5928, -0.8054, 0]}
  - {name: rh_thproximal_pad, link: rh_thproximal, point: [-0.0062, -0.0085, 0.02], normal: [-0.5928, -0.8054, 0]}
  - {name: rh_thbase_pad, link: rh_thbase, point: [-0.0077, -0.0105, 0], normal: [-0.5928, -0.8054, 0]}
# Link frames, metres: each collision geom's long axis, inset by half its inradius;
# the fingertip links keep only the proximal half.
skeleton:
  rh_palm:
    - [[0.011, 0.0085, -0.0093], [0.011, 0.0085, 0.0852]]
    # a grid 3 mm behind the palm's front face (normal -y): the box-centre segments sit 8 mm back
    - [[-0.017, -0.009, -0.008], [-0.017, -0.009, 0.084]]
    - [[-0.002, -0.009, -0.008], [-0.002, -0.009, 0.084]]
    - [[0.013, -0.009, -0.008], [0.013, -0.009, 0.084]]
    - [[-0.018, -0.009, 0.0], [0.014, -0.009, 0.0]]
    - [[-0.018, -0.009, 0.04], [0.014, -0.009, 0.04]]
    - [[-0.018, -0.009, 0.08], [0.014, -0.009, 0.08]]
    - [[-0.002, -0.0035, -0.0067], [-0.002, -0.0035, 0.0827]]
    - [[0.0185, -0.0035, 0.082], [0.0395, -0.0035, 0.082]]
    - [[0.0173, -0.0034, 0.07], [0.0357, 0.0014, 0.07]]
    - [[0.0315, -0.0167, 0.001], [0.0315, -0.0003, 0.001]]
    - [[0.0125, -0.015, -0.0097], [0.0125, -0.015, 0.0177]]
    - [[0.011, -0.011, 0.089], [0.011, 0.011, 0.089]]
    - [[-0.03, 0, -0.006], [-0.03, 0, 0.024]]
  rh_ffdistal:
    - [[0.0005, -0.0022, 0.009], [0.0003, -0.0008, 0.0191]]
  rh_ffmiddle:
    - [[0, 0, -0.0045], [0, 0, 0.0295]]
  rh_ffproximal:
    - [[0, 0, 0.0005], [0, 0, 0.0495]]
  rh_ffknuckle:
    - [[-0.0045, 0, -0], [0.0045, 0, 0]]
  rh_mfdistal:
    - [[0.0005, -0.0022, 0.009], [0.0003, -0.0008, 0.0191]]
  rh_mfmiddle:
    - [[0, 0, -0.0045], [0, 0, 0.0295]]
  rh_mfproximal:
    - [[0, 0, 0.0005], [0, 0, 0.0495]]
  rh_mfknuckle:
    - [[-0.0045, 0, -0], [0.0045, 0, 0]]
  rh_rfdistal:
    - [[0.0005, -0.0022, 0.009], [0.0003, -0.0008, 0.0191]]
  rh_rfmiddle:
    - [[0, 0, -0.0045], [0, 0, 0.0295]]
  rh_rfproximal:
    - [[0, 0, 0.0005], [0, 0, 0.0495]]
  rh_rfknuckle:
    - [[-0.0045, 0, -0], [0.0045, 0, 0]]
  rh_lfdistal:
    - [[0.0005, -0.0022, 0.009], [0.0003, -0.0008, 0.0191]]
  rh_lfmiddle:
    - [[0, 0, -0.0045], [0, 0, 0.0295]]
  rh_lfproximal:
    - [[0, 0, 0.0005], [0, 0, 0.0495]]
  rh_lfknuckle:
    - [[-0.0045, 0, -0], [0.0045, 0, 0]]
  rh_lfmetacarpal:
    - [[0.002, 0, 0.0135], [0.002, 0, 0.0525]]
  rh_thdistal:
    - [[0, -0.0032, 0.0112], [-0.0004, -0.0013, 0.0215]]
  rh_thmiddle:
    - [[0, 0, -0.0015], [0, 0, 0.0255]]
    - [[0, 0, 0.025], [0, 0, 0.035]]
  rh_thhub:
    - [[0, 0, -0.0055], [0, 0, 0.0055]]
  rh_thproximal:
    - [[0, 0, 0.0058], [0, 0, 0.0342]]
  rh_thbase:
    - [[0, 0, -0.0065], [0, 0, 0.0065]]
