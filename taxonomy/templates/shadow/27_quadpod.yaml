# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 27_quadpod
joint_units: rad
joints: {rh_FFJ4: -0.349066, rh_FFJ3: 0.438123, rh_FFJ2: 1.352655, rh_FFJ1: 0.0, rh_MFJ4: 0.319812, rh_MFJ3: 0.177549,
  rh_MFJ2: 1.461905, rh_MFJ1: 0.0, rh_RFJ4: -0.258145, rh_RFJ3: 0.515355, rh_RFJ2: 1.350964, rh_RFJ1: 0.0, rh_LFJ5: 0.0,
  rh_LFJ4: 0.0, rh_LFJ3: 1.4, rh_LFJ2: 1.4, rh_LFJ1: 1.0, rh_THJ5: 0.857533, rh_THJ4: 0.984448, rh_THJ3: -0.20944,
  rh_THJ2: -0.28797, rh_THJ1: 0.050676}
contacts:
- link: rh_ffdistal
  point: [-0.006124, -0.003142, 0.025072]
  normal: [-0.78688, -0.564215, 0.249962]
- link: rh_mfdistal
  point: [0.003065, -0.00395, 0.028693]
  normal: [0.303116, -0.845074, 0.440421]
- link: rh_rfdistal
  point: [0.006922, -0.0022, 0.023601]
  normal: [0.922127, -0.339041, 0.186368]
- link: rh_thdistal
  point: [0.008033, -0.004123, 0.024164]
  normal: [0.764359, -0.604167, 0.225249]
n_evo: 0
notes: index, middle, ring and thumb pads on a virtual 2.5 cm-radius ball
