# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 5_light_tool
joint_units: rad
joints: {rh_FFJ4: -0.000322, rh_FFJ3: 1.2404, rh_FFJ2: 1.044231, rh_FFJ1: 1.105342, rh_MFJ4: 0.000785, rh_MFJ3: 1.327126,
  rh_MFJ2: 0.97741, rh_MFJ1: 1.13342, rh_RFJ4: 0.000322, rh_RFJ3: 1.2404, rh_RFJ2: 1.044231, rh_RFJ1: 1.105342,
  rh_LFJ5: 0.030247, rh_LFJ4: 0.022917, rh_LFJ3: 1.08794, rh_LFJ2: 1.029558, rh_LFJ1: 1.347168, rh_THJ5: 0.178641,
  rh_THJ4: 0.700258, rh_THJ3: 0.20944, rh_THJ2: -0.058245, rh_THJ1: 0.995187}
contacts:
- link: rh_ffproximal
  point: [2.0e-06, -0.009, 0.034592]
  normal: [0.000227, -1.0, 0.0]
- link: rh_ffmiddle
  point: [2.0e-06, -0.009, 0.014166]
  normal: [0.000185, -1.0, 0.0]
- link: rh_ffdistal
  point: [0.000197, -0.007258, 0.012794]
  normal: [-6.8e-05, -0.999203, 0.039929]
- link: rh_mfproximal
  point: [-5.0e-06, -0.009, 0.035441]
  normal: [-0.000596, -1.0, 0.0]
- link: rh_mfmiddle
  point: [-4.0e-06, -0.009, 0.013919]
  normal: [-0.000475, -1.0, 0.0]
- link: rh_mfdistal
  point: [0.000209, -0.007231, 0.01338]
  normal: [6.8e-05, -0.997192, 0.07489]
- link: rh_rfproximal
  point: [2.0e-06, -0.009, 0.034592]
  normal: [0.000227, -1.0, 0.0]
- link: rh_rfmiddle
  point: [2.0e-06, -0.009, 0.014166]
  normal: [0.000185, -1.0, 0.0]
- link: rh_rfdistal
  point: [0.000197, -0.007258, 0.012794]
  normal: [-6.8e-05, -0.999203, 0.039929]
- link: rh_lfproximal
  point: [-6.0e-06, -0.009, 0.034065]
  normal: [-0.000659, -1.0, 0.0]
- link: rh_lfmiddle
  point: [0.000232, -0.008997, 0.010466]
  normal: [0.02582, -0.999667, 0.0]
- link: rh_lfdistal
  point: [0.000408, -0.007147, 0.014492]
  normal: [6.8e-05, -0.997192, 0.07489]
- link: rh_thdistal
  point: [-0.007416, -0.00747, 0.010848]
  normal: [-0.566799, -0.821277, 0.065133]
n_evo: 0
notes: the four fingers round a virtual 1.2 cm-radius handle held off the palm, adducted thumb pad on top
