# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 20_writing_tripod
joint_units: rad
joints: {rh_FFJ4: 0.128896, rh_FFJ3: 0.553357, rh_FFJ2: 1.005965, rh_FFJ1: 1.005965, rh_MFJ4: 0.349066, rh_MFJ3: 1.467857,
  rh_MFJ2: 0.627879, rh_MFJ1: 0.627879, rh_RFJ4: 0.0, rh_RFJ3: 1.2, rh_RFJ2: 1.2, rh_RFJ1: 1.2, rh_LFJ5: 0.0, rh_LFJ4: 0.0,
  rh_LFJ3: 1.2, rh_LFJ2: 1.2, rh_LFJ1: 1.2, rh_THJ5: 0.303682, rh_THJ4: 0.529748, rh_THJ3: 0.20944, rh_THJ2: -0.075047,
  rh_THJ1: 1.5708}
contacts:
- link: rh_mfmiddle
  point: [0.009, -1.2e-05, 0.020448]
  normal: [0.999999, -0.001334, 0.0]
- link: rh_ffdistal
  point: [-0.002995, -0.000672, 0.031533]
  normal: [-0.323175, -0.322171, 0.889811]
- link: rh_thdistal
  point: [0.006274, -0.003284, 0.030108]
  normal: [0.573844, -0.662481, 0.481479]
- link: rh_palm
  point: [0.042, -0.01137, 0.079332]
  normal: [1.0, 0.0, 0.0]
n_evo: 0
notes: a virtual pen (6 mm radius) on the radial side of the middle finger's middle phalanx, index pad on top, thumb
  pad opposite, its back resting on the palm by the index knuckle
