# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 15_fixed_hook
joint_units: rad
joints: {rh_FFJ4: 0.039467, rh_FFJ3: 1.449577, rh_FFJ2: 1.413523, rh_FFJ1: 1.153288, rh_MFJ4: 0.08264, rh_MFJ3: 1.5708,
  rh_MFJ2: 1.328758, rh_MFJ1: 1.034498, rh_RFJ4: -0.080771, rh_RFJ3: 1.5708, rh_RFJ2: 1.321132, rh_RFJ1: 1.07361,
  rh_LFJ5: 0.0, rh_LFJ4: -0.051323, rh_LFJ3: 1.493873, rh_LFJ2: 1.37202, rh_LFJ1: 1.183434, rh_THJ5: 0.349485, rh_THJ4: 0.602388,
  rh_THJ3: -0.20944, rh_THJ2: -0.348186, rh_THJ1: 0.5}
contacts:
- link: rh_ffproximal
  point: [0.000919, -0.008953, 0.022673]
  normal: [0.102156, -0.994768, 0.0]
- link: rh_ffmiddle
  point: [0.000499, -0.008986, 0.016942]
  normal: [0.055497, -0.998459, 0.0]
- link: rh_ffdistal
  point: [-0.000858, -0.006708, 0.018441]
  normal: [-0.00013, -0.989328, 0.145704]
- link: rh_mfproximal
  point: [0.000596, -0.00898, 0.025]
  normal: [0.066209, -0.997806, 0.0]
- link: rh_mfmiddle
  point: [0.000301, -0.008995, 0.019544]
  normal: [0.033484, -0.999439, 0.0]
- link: rh_mfdistal
  point: [-0.000381, -0.006839, 0.017544]
  normal: [0.000159, -0.989426, 0.145041]
- link: rh_rfproximal
  point: [0.000613, -0.008979, 0.025]
  normal: [0.068083, -0.99768, 0.0]
- link: rh_rfmiddle
  point: [0.000307, -0.008995, 0.018677]
  normal: [0.034122, -0.999418, 0.0]
- link: rh_rfdistal
  point: [-0.000456, -0.006803, 0.017789]
  normal: [0.000159, -0.989426, 0.145041]
- link: rh_lfproximal
  point: [0.000843, -0.00896, 0.023456]
  normal: [0.093614, -0.995609, 0.0]
- link: rh_lfmiddle
  point: [0.000436, -0.008989, 0.016401]
  normal: [0.048489, -0.998824, 0.0]
- link: rh_lfdistal
  point: [-0.000846, -0.006667, 0.018716]
  normal: [-0.00013, -0.989328, 0.145704]
- link: rh_thmiddle
  point: [-0.008825, 0.001765, 0.009085]
  normal: [-0.980571, 0.196165, 0.0]
- link: rh_palm
  point: [-0.010562, -0.012, 0.070416]
  normal: [0.0, -1.0, 0.0]
n_evo: 0
notes: the four fingers hooked round a virtual 1.2 cm-radius handle against the palm, thumb middle phalanx on it
