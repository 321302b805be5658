# Shadow Dexterous Hand E3M5 (right), from MuJoCo Menagerie. See README.md.
schema_version: 1
name: shadow
description: Shadow Dexterous Hand (right), wrist joints locked, 22 DoF, MuJoCo Menagerie shadow_hand.
model: {menagerie: shadow_hand, entry: right_hand}
root_body: rh_palm
palm_normal: [0, -1, 0]
grasp_centre: [0.0, -0.05, 0.06]
locked_joints: [rh_WRJ2, rh_WRJ1]
fingers:
  - {name: index, links: [rh_ffdistal, rh_ffmiddle, rh_ffproximal, rh_ffknuckle], tip_link: rh_ffdistal}
  - {name: middle, links: [rh_mfdistal, rh_mfmiddle, rh_mfproximal, rh_mfknuckle], tip_link: rh_mfdistal}
  - {name: ring, links: [rh_rfdistal, rh_rfmiddle, rh_rfproximal, rh_rfknuckle], tip_link: rh_rfdistal}
  - {name: little, links: [rh_lfdistal, rh_lfmiddle, rh_lfproximal, rh_lfknuckle, rh_lfmetacarpal], tip_link: rh_lfdistal}
  - {name: thumb, links: [rh_thdistal, rh_thmiddle, rh_thhub, rh_thproximal, rh_thbase], tip_link: rh_thdistal}
palm_links: [rh_palm]
