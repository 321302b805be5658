# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 5_light_tool
joint_units: rad
joints: {rh_FFJ4: 0.002317, rh_FFJ3: 1.411761, rh_FFJ2: 1.182571, rh_FFJ1: 1.182571, rh_MFJ4: 0.002602, rh_MFJ3: 1.492018,
  rh_MFJ2: 1.136768, rh_MFJ1: 1.136768, rh_RFJ4: -0.002317, rh_RFJ3: 1.411761, rh_RFJ2: 1.182571, rh_RFJ1: 1.182571,
  rh_LFJ5: 0.0, rh_LFJ4: -0.000221, rh_LFJ3: 1.237498, rh_LFJ2: 1.260127, rh_LFJ1: 1.260127, rh_THJ5: -0.946522,
  rh_THJ4: 0.514947, rh_THJ3: 0.20944, rh_THJ2: 0.698132, rh_THJ1: 1.46324}
contacts:
- link: rh_ffproximal
  point: [-1.8e-05, -0.009, 0.024479]
  normal: [-0.001974, -0.999998, 0.0]
- link: rh_ffmiddle
  point: [-1.0e-05, -0.009, 0.014614]
  normal: [-0.00114, -0.999999, 0.0]
- link: rh_ffdistal
  point: [0.000231, -0.006518, 0.019707]
  normal: [8.2e-05, -0.984921, 0.173006]
- link: rh_mfproximal
  point: [-2.0e-05, -0.009, 0.026024]
  normal: [-0.002274, -0.999997, 0.0]
- link: rh_mfmiddle
  point: [-1.1e-05, -0.009, 0.015727]
  normal: [-0.001224, -0.999999, 0.0]
- link: rh_mfdistal
  point: [0.000242, -0.006537, 0.019604]
  normal: [-2.4e-05, -0.987219, 0.159371]
- link: rh_rfproximal
  point: [-1.8e-05, -0.009, 0.024479]
  normal: [-0.001974, -0.999998, 0.0]
- link: rh_rfmiddle
  point: [-1.0e-05, -0.009, 0.014614]
  normal: [-0.00114, -0.999999, 0.0]
- link: rh_rfdistal
  point: [0.000231, -0.006518, 0.019707]
  normal: [8.2e-05, -0.984921, 0.173006]
- link: rh_lfproximal
  point: [-1.0e-06, -0.009, 0.022697]
  normal: [-0.000165, -1.0, 0.0]
- link: rh_lfmiddle
  point: [-1.0e-06, -0.009, 0.012251]
  normal: [-0.000126, -1.0, 0.0]
- link: rh_lfdistal
  point: [0.000201, -0.006521, 0.019695]
  normal: [8.2e-05, -0.984921, 0.173006]
- link: rh_thdistal
  point: [-0.009767, -0.004777, 0.010536]
  normal: [-0.890404, -0.453596, -0.037838]
- link: rh_palm
  point: [0.0, -0.012, 0.075]
  normal: [0.0, -1.0, 0.0]
n_evo: 0
notes: palm and the four fingers round a virtual 1.5 cm-radius handle, the adducted thumb pad on it beyond the index
