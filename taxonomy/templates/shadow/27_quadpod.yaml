# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 27_quadpod
joint_units: rad
joints: {rh_FFJ4: -0.349066, rh_FFJ3: 0.584662, rh_FFJ2: 0.788342, rh_FFJ1: 0.788342, rh_MFJ4: 0.336973, rh_MFJ3: 0.299598,
  rh_MFJ2: 0.868384, rh_MFJ1: 0.868384, rh_RFJ4: -0.287153, rh_RFJ3: 0.638661, rh_RFJ2: 0.815986, rh_RFJ1: 0.815986,
  rh_LFJ5: 0.0, rh_LFJ4: 0.0, rh_LFJ3: 1.4, rh_LFJ2: 1.2, rh_LFJ1: 1.2, rh_THJ5: 0.857533, rh_THJ4: 0.984448, rh_THJ3: -0.20944,
  rh_THJ2: -0.28797, rh_THJ1: 0.050676}
contacts:
- link: rh_ffdistal
  point: [-0.005935, -0.002164, 0.027719]
  normal: [-0.807693, -0.516471, 0.284411]
- link: rh_mfdistal
  point: [0.002841, -0.002747, 0.030356]
  normal: [0.26944, -0.673224, 0.688601]
- link: rh_rfdistal
  point: [0.006638, -0.001328, 0.02634]
  normal: [0.930972, -0.302487, 0.204431]
- link: rh_thdistal
  point: [0.008033, -0.004123, 0.024164]
  normal: [0.764359, -0.604167, 0.225249]
n_evo: 0
notes: index, middle, ring and thumb pads on a virtual 2.5 cm-radius ball
