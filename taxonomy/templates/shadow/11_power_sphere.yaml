# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 11_power_sphere
joint_units: rad
joints: {rh_FFJ4: -0.031809, rh_FFJ3: 0.971159, rh_FFJ2: 0.038365, rh_FFJ1: 1.176812, rh_MFJ4: -0.078662, rh_MFJ3: 0.748368,
  rh_MFJ2: 0.598569, rh_MFJ1: 0.406207, rh_RFJ4: -0.131471, rh_RFJ3: 0.643439, rh_RFJ2: 0.793248, rh_RFJ1: 0.137567,
  rh_LFJ5: 0.0, rh_LFJ4: -0.220552, rh_LFJ3: 0.779371, rh_LFJ2: 0.530161, rh_LFJ1: 0.692047, rh_THJ5: 0.639553,
  rh_THJ4: 0.952501, rh_THJ3: -0.20944, rh_THJ2: -0.698132, rh_THJ1: 1.102018}
contacts:
- link: rh_ffmiddle
  point: [-0.005039, -0.007457, 0.008415]
  normal: [-0.559938, -0.828535, 0.0]
- link: rh_ffdistal
  point: [-0.005314, -0.003545, 0.026359]
  normal: [-0.663663, -0.691355, 0.28562]
- link: rh_mfmiddle
  point: [-0.001577, -0.008849, 0.025446]
  normal: [-0.175274, -0.983274, 0.049508]
- link: rh_mfdistal
  point: [-0.0032, -0.006695, 0.018233]
  normal: [-0.14469, -0.979479, 0.140308]
- link: rh_rfmiddle
  point: [0.001578, -0.008664, 0.026856]
  normal: [0.175318, -0.962677, 0.206198]
- link: rh_rfdistal
  point: [0.003486, -0.007112, 0.014321]
  normal: [0.146551, -0.984819, 0.093029]
- link: rh_lfmiddle
  point: [0.00489, -0.007552, 0.025239]
  normal: [0.543314, -0.839109, 0.026576]
- link: rh_lfdistal
  point: [0.005348, -0.004805, 0.02254]
  normal: [0.605118, -0.760394, 0.235868]
- link: rh_thdistal
  point: [0.009043, -0.004958, 0.01665]
  normal: [0.83485, -0.537729, 0.117785]
- link: rh_thmiddle
  point: [-0.005201, -0.007345, 0.016269]
  normal: [-0.57787, -0.816129, 0.0]
n_evo: 0
notes: middle and distal phalanges of every finger and the thumb round a virtual 4.5 cm-radius ball
