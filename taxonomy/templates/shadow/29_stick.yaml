# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 29_stick
joint_units: rad
joints: {rh_FFJ4: 0.254149, rh_FFJ3: 1.313987, rh_FFJ2: 0.3, rh_FFJ1: 0.2, rh_MFJ4: 0.104063, rh_MFJ3: 1.5708, rh_MFJ2: 1.250724,
  rh_MFJ1: 1.139647, rh_RFJ4: -0.105633, rh_RFJ3: 1.5708, rh_RFJ2: 1.258509, rh_RFJ1: 1.111821, rh_LFJ5: 0.0, rh_LFJ4: -0.068398,
  rh_LFJ3: 1.48731, rh_LFJ2: 1.341538, rh_LFJ1: 1.119881, rh_THJ5: -0.417349, rh_THJ4: 0.532605, rh_THJ3: 0.20944,
  rh_THJ2: 0.601207, rh_THJ1: 1.561826}
contacts:
- link: rh_mfproximal
  point: [0.000724, -0.008971, 0.025]
  normal: [0.080474, -0.996757, 0.0]
- link: rh_mfmiddle
  point: [0.000279, -0.008996, 0.016818]
  normal: [0.030964, -0.99952, 0.0]
- link: rh_mfdistal
  point: [-0.001407, -0.006597, 0.019189]
  normal: [-0.00013, -0.989328, 0.145704]
- link: rh_rfproximal
  point: [0.000716, -0.008972, 0.025]
  normal: [0.079517, -0.996834, 0.0]
- link: rh_rfmiddle
  point: [0.000274, -0.008996, 0.017399]
  normal: [0.030494, -0.999535, 0.0]
- link: rh_rfdistal
  point: [-0.001371, -0.006639, 0.018907]
  normal: [-0.00013, -0.989328, 0.145704]
- link: rh_lfproximal
  point: [0.000977, -0.008947, 0.0232]
  normal: [0.108545, -0.994092, 0.0]
- link: rh_lfmiddle
  point: [0.000385, -0.008992, 0.017177]
  normal: [0.042725, -0.999087, 0.0]
- link: rh_lfdistal
  point: [-0.001999, -0.006635, 0.01893]
  normal: [-0.00013, -0.989328, 0.145704]
- link: rh_ffproximal
  point: [-0.000422, -0.00899, 0.020104]
  normal: [-0.046931, -0.998898, 0.0]
- link: rh_lfmetacarpal
  point: [-0.008594, -0.012, 0.042971]
  normal: [0.0, -1.0, 0.0]
- link: rh_thdistal
  point: [-0.007859, -0.004286, 0.02426]
  normal: [-0.731409, -0.64594, 0.218637]
- link: rh_palm
  point: [-0.013846, -0.012, 0.069231]
  normal: [0.0, -1.0, 0.0]
n_evo: 0
notes: a virtual 1.3 cm-radius stick wrapped by middle, ring and little against the palm, index proximal and thumb
  on it
