# Wonik Allegro hand (right), from MuJoCo Menagerie. See README.md for provenance and licence.
schema_version: 1
name: allegro
description: Wonik Robotics Allegro Hand V3 (right), 16 DoF, MuJoCo Menagerie wonik_allegro.
model: {menagerie: wonik_allegro, entry: right_hand}
root_body: palm
palm_normal: [1, 0, 0]
grasp_centre: [0.05, 0.0, -0.04]
fingers:
  - {name: index, links: [ff_tip, ff_distal, ff_medial, ff_proximal, ff_base], tip_link: ff_tip}
  - {name: middle, links: [mf_tip, mf_distal, mf_medial, mf_proximal, mf_base], tip_link: mf_tip}
  - {name: ring, links: [rf_tip, rf_distal, rf_medial, rf_proximal, rf_base], tip_link: rf_tip}
  - {name: thumb, links: [th_tip, th_distal, th_medial, th_proximal, th_base], tip_link: th_tip}
palm_links: [palm]
