# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 32_ventral
joint_units: rad
joints: {rh_FFJ4: 0.048665, rh_FFJ3: 1.5708, rh_FFJ2: 1.5708, rh_FFJ1: 1.2, rh_MFJ4: -0.0489, rh_MFJ3: 1.219585,
  rh_MFJ2: 1.5708, rh_MFJ1: 0.946536, rh_RFJ4: 0.0668, rh_RFJ3: 1.217393, rh_RFJ2: 1.5708, rh_RFJ1: 1.000034, rh_LFJ5: 0.0,
  rh_LFJ4: 0.0585, rh_LFJ3: 1.213849, rh_LFJ2: 1.5708, rh_LFJ1: 0.968466, rh_THJ5: -0.74834, rh_THJ4: 0.35653, rh_THJ3: -0.20944,
  rh_THJ2: 0.698132, rh_THJ1: 1.183252}
contacts:
- link: rh_mfdistal
  point: [0.001706, -0.00377, 0.02945]
  normal: [0.049124, -0.816595, 0.575116]
- link: rh_rfdistal
  point: [0.001949, -0.0028, 0.03054]
  normal: [0.179806, -0.647267, 0.740753]
- link: rh_lfdistal
  point: [0.001809, -0.003353, 0.029995]
  normal: [0.05434, -0.747883, 0.661602]
- link: rh_ffmiddle
  point: [0.000285, -0.008995, 0.019654]
  normal: [0.03165, -0.999499, 0.0]
- link: rh_lfmetacarpal
  point: [-0.005017, -0.012, 0.031733]
  normal: [0.0, -1.0, 0.0]
- link: rh_thdistal
  point: [-0.010328, -0.003091, 0.010152]
  normal: [-0.917583, -0.226881, -0.326446]
- link: rh_palm
  point: [-0.01789, -0.012, 0.059633]
  normal: [0.0, -1.0, 0.0]
n_evo: 0
notes: a virtual 1 cm-radius stick pressed on the palm by the fingertips, index middle phalanx and thumb on it
