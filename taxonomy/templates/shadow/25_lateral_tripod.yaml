# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 25_lateral_tripod
joint_units: rad
joints: {rh_FFJ4: -0.002308, rh_FFJ3: 0.623887, rh_FFJ2: 0.954156, rh_FFJ1: 0.954156, rh_MFJ4: 0.349066, rh_MFJ3: 1.336101,
  rh_MFJ2: 1.46474, rh_MFJ1: 1.46474, rh_RFJ4: 0.0, rh_RFJ3: 1.2, rh_RFJ2: 1.2, rh_RFJ1: 1.2, rh_LFJ5: 0.0, rh_LFJ4: 0.0,
  rh_LFJ3: 1.2, rh_LFJ2: 1.2, rh_LFJ1: 1.2, rh_THJ5: 0.280117, rh_THJ4: 0.444207, rh_THJ3: 0.20944, rh_THJ2: 0.013805,
  rh_THJ1: 1.5708}
contacts:
- link: rh_mfmiddle
  point: [0.008967, -0.000765, 0.022825]
  normal: [0.996385, -0.084952, 0.0]
- link: rh_ffdistal
  point: [0.001006, -0.003055, 0.030346]
  normal: [-0.000461, -0.705543, 0.708667]
- link: rh_thdistal
  point: [0.007157, -0.001563, 0.030773]
  normal: [0.688232, -0.452156, 0.567355]
n_evo: 0
notes: a virtual 1 cm-radius, 3 cm-long peg pressed by the thumb pad on the radial side of the middle finger's middle
  phalanx, the index pad on top
