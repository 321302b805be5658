# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 16_lateral
joint_units: rad
joints: {rh_FFJ4: -0.109419, rh_FFJ3: 1.107975, rh_FFJ2: 1.542692, rh_FFJ1: 0.6, rh_MFJ4: 0.0, rh_MFJ3: 1.2, rh_MFJ2: 1.4,
  rh_MFJ1: 1.0, rh_RFJ4: 0.0, rh_RFJ3: 1.2, rh_RFJ2: 1.4, rh_RFJ1: 1.0, rh_LFJ5: 0.0, rh_LFJ4: 0.0, rh_LFJ3: 1.2,
  rh_LFJ2: 1.4, rh_LFJ1: 1.0, rh_THJ5: 0.753047, rh_THJ4: 0.633724, rh_THJ3: 0.003651, rh_THJ2: -0.39663, rh_THJ1: 1.173185}
contacts:
- link: rh_ffmiddle
  point: [0.008999, 0.000157, 0.012105]
  normal: [0.999848, 0.01741, 0.0]
- link: rh_thdistal
  point: [0.009041, -0.002522, 0.023913]
  normal: [0.900795, -0.390906, 0.189106]
n_evo: 0
notes: thumb pad pressing a virtual 4 mm card (a key) on the radial side of the index middle phalanx
