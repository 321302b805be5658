# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 12_precision_disk
joint_units: rad
joints: {rh_FFJ4: -0.20159, rh_FFJ3: 0.602242, rh_FFJ2: 0.756545, rh_FFJ1: 0.756545, rh_MFJ4: -0.102078, rh_MFJ3: 0.556368,
  rh_MFJ2: 0.681121, rh_MFJ1: 0.681121, rh_RFJ4: -0.172214, rh_RFJ3: 0.548111, rh_RFJ2: 0.658555, rh_RFJ1: 0.658555,
  rh_LFJ5: 0.041658, rh_LFJ4: -0.349066, rh_LFJ3: 0.534433, rh_LFJ2: 0.782555, rh_LFJ1: 0.782555, rh_THJ5: 0.455628,
  rh_THJ4: 0.91845, rh_THJ3: -0.20944, rh_THJ2: -0.459798, rh_THJ1: 1.173344}
contacts:
- link: rh_ffdistal
  point: [-0.004445, -0.003313, 0.02857]
  normal: [-0.541272, -0.729907, 0.417445]
- link: rh_mfdistal
  point: [-0.002274, -0.004869, 0.026714]
  normal: [-0.129486, -0.944879, 0.300726]
- link: rh_rfdistal
  point: [0.002723, -0.005345, 0.024756]
  normal: [0.197284, -0.945433, 0.259297]
- link: rh_lfdistal
  point: [0.004785, -0.003028, 0.02849]
  normal: [0.614332, -0.678202, 0.403284]
- link: rh_thdistal
  point: [0.00769, -0.005239, 0.022002]
  normal: [0.697398, -0.685634, 0.208668]
- link: rh_thmiddle
  point: [-0.007826, -0.004444, 0.007861]
  normal: [-0.86958, -0.493792, 0.0]
n_evo: 0
notes: five pads and the thumb middle phalanx round the rim of a virtual disk (4.5 cm radius, 4 cm thick)
