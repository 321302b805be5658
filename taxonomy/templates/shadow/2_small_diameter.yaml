# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 2_small_diameter
joint_units: rad
joints: {rh_FFJ4: 0.003199, rh_FFJ3: 1.456143, rh_FFJ2: 0.816359, rh_FFJ1: 1.196223, rh_MFJ4: 0.002523, rh_MFJ3: 1.5708,
  rh_MFJ2: 0.554253, rh_MFJ1: 1.440509, rh_RFJ4: -0.003199, rh_RFJ3: 1.456143, rh_RFJ2: 0.816359, rh_RFJ1: 1.196223,
  rh_LFJ5: 0.0, rh_LFJ4: -0.000711, rh_LFJ3: 1.213544, rh_LFJ2: 1.236891, rh_LFJ1: 0.6561, rh_THJ5: 0.0, rh_THJ4: 0.0,
  rh_THJ3: 0.0, rh_THJ2: 0.0, rh_THJ1: 0.0}
contacts:
- link: rh_ffproximal
  point: [-2.6e-05, -0.009, 0.028701]
  normal: [-0.002896, -0.999996, 0.0]
- link: rh_ffmiddle
  point: [-2.0e-05, -0.009, 0.011049]
  normal: [-0.00223, -0.999998, 0.0]
- link: rh_ffdistal
  point: [0.000219, -0.006154, 0.021691]
  normal: [3.0e-05, -0.979279, 0.202517]
- link: rh_mfproximal
  point: [-2.1e-05, -0.009, 0.032]
  normal: [-0.002307, -0.999997, 0.0]
- link: rh_mfmiddle
  point: [-1.7e-05, -0.009, 0.005262]
  normal: [-0.001895, -0.999998, 0.0]
- link: rh_mfdistal
  point: [0.000208, -0.005237, 0.025559]
  normal: [-1.1e-05, -0.968466, 0.249147]
- link: rh_rfproximal
  point: [-2.6e-05, -0.009, 0.028701]
  normal: [-0.002896, -0.999996, 0.0]
- link: rh_rfmiddle
  point: [-2.0e-05, -0.009, 0.011049]
  normal: [-0.00223, -0.999998, 0.0]
- link: rh_rfdistal
  point: [0.000219, -0.006154, 0.021691]
  normal: [3.0e-05, -0.979279, 0.202517]
- link: rh_lfproximal
  point: [-5.0e-06, -0.009, 0.02351]
  normal: [-0.000596, -1.0, 0.0]
- link: rh_lfmiddle
  point: [-4.0e-06, -0.009, 0.019904]
  normal: [-0.000451, -1.0, 0.0]
- link: rh_lfdistal
  point: [0.000206, -0.007239, 0.013271]
  normal: [-6.8e-05, -0.998425, 0.056108]
- link: rh_palm
  point: [0.0, -0.012, 0.068]
  normal: [0.0, -1.0, 0.0]
n_evo: 0
notes: palm and every phalanx of the four fingers wrapped round a virtual 2 cm-radius bar; thumb free
