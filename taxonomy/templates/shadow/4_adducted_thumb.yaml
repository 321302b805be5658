# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 4_adducted_thumb
joint_units: rad
joints: {rh_FFJ4: 0.009675, rh_FFJ3: 1.117674, rh_FFJ2: 0.916118, rh_FFJ1: 0.916118, rh_MFJ4: 0.017118, rh_MFJ3: 1.182579,
  rh_MFJ2: 0.90375, rh_MFJ1: 0.90375, rh_RFJ4: -0.009675, rh_RFJ3: 1.117674, rh_RFJ2: 0.916118, rh_RFJ1: 0.916118,
  rh_LFJ5: 0.0, rh_LFJ4: 0.003023, rh_LFJ3: 0.987052, rh_LFJ2: 0.920698, rh_LFJ1: 0.920698, rh_THJ5: -0.354504,
  rh_THJ4: 1.093886, rh_THJ3: 0.20944, rh_THJ2: 0.558373, rh_THJ1: 1.5708}
contacts:
- link: rh_ffproximal
  point: [-7.3e-05, -0.009, 0.024511]
  normal: [-0.008105, -0.999967, 0.0]
- link: rh_ffdistal
  point: [7.2e-05, -0.006548, 0.019523]
  normal: [-0.00013, -0.989328, 0.145704]
- link: rh_mfproximal
  point: [-0.000134, -0.008999, 0.025164]
  normal: [-0.014861, -0.99989, 0.0]
- link: rh_mfdistal
  point: [-4.0e-05, -0.006435, 0.020183]
  normal: [8.2e-05, -0.984921, 0.173006]
- link: rh_rfproximal
  point: [-7.3e-05, -0.009, 0.024511]
  normal: [-0.008105, -0.999967, 0.0]
- link: rh_rfdistal
  point: [7.2e-05, -0.006548, 0.019523]
  normal: [-0.00013, -0.989328, 0.145704]
- link: rh_lfproximal
  point: [2.1e-05, -0.009, 0.024535]
  normal: [0.002299, -0.999997, 0.0]
- link: rh_lfdistal
  point: [0.000246, -0.006948, 0.01664]
  normal: [7.0e-06, -0.994507, 0.104671]
- link: rh_lfmetacarpal
  point: [0.0, -0.012, 0.05429]
  normal: [0.0, -1.0, 0.0]
- link: rh_thdistal
  point: [-0.006156, -0.003655, 0.0297]
  normal: [-0.539454, -0.714383, 0.445697]
- link: rh_palm
  point: [0.0, -0.012, 0.075]
  normal: [0.0, -1.0, 0.0]
n_evo: 0
notes: palm and fingers round a virtual 2.5 cm-radius bar, the adducted thumb pad on its far side
