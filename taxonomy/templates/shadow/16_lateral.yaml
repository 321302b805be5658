# Authored by tools/templates/author_shadow.py; review with `dexonomy templates check`.
schema_version: 1
hand: shadow
type: 16_lateral
joint_units: rad
joints: {rh_FFJ4: -0.135967, rh_FFJ3: 1.103021, rh_FFJ2: 1.53869, rh_FFJ1: 1.53869, rh_MFJ4: 0.0, rh_MFJ3: 1.2,
  rh_MFJ2: 1.2, rh_MFJ1: 1.2, rh_RFJ4: 0.0, rh_RFJ3: 1.2, rh_RFJ2: 1.2, rh_RFJ1: 1.2, rh_LFJ5: 0.0, rh_LFJ4: 0.0,
  rh_LFJ3: 1.2, rh_LFJ2: 1.2, rh_LFJ1: 1.2, rh_THJ5: 0.774713, rh_THJ4: 0.623366, rh_THJ3: 0.024499, rh_THJ2: -0.422296,
  rh_THJ1: 1.170201}
contacts:
- link: rh_ffmiddle
  point: [0.008998, 0.000179, 0.012071]
  normal: [0.999802, 0.019884, 0.0]
- link: rh_thdistal
  point: [0.009073, -0.002473, 0.023864]
  normal: [0.900795, -0.390906, 0.189106]
n_evo: 0
notes: thumb pad pressing a virtual 4 mm card (a key) on the radial side of the index middle phalanx
