# Authored by tools/author_templates.py; review with `dexonomy templates check`.
schema_version: 1
hand: allegro
type: fingertip
joint_units: rad
joints: {ffj0: -0.100103, ffj1: 0.79894, ffj2: 0.743564, ffj3: 0.642851, mfj0: 0.0, mfj1: 0.561153, mfj2: 0.782277,
  mfj3: 0.748319, rfj0: 0.100103, rfj1: 0.79894, rfj2: 0.743564, rfj3: 0.642851, thj0: 0.987376, thj1: 0.439544,
  thj2: 0.754919, thj3: 0.635268}
contacts:
- link: ff_tip
  point: [0.00607, -0.008897, 0.034291]
  normal: [0.505842, -0.741449, 0.440882]
- link: mf_tip
  point: [0.009149, 0.0, 0.036765]
  normal: [0.762389, 0.0, 0.647119]
- link: rf_tip
  point: [0.00607, 0.008897, 0.034291]
  normal: [0.505842, 0.741449, 0.440882]
- link: th_tip
  point: [0.005242, 0.008875, 0.049145]
  normal: [0.436817, 0.739582, 0.512064]
n_evo: 0
notes: four fingertip pads on a virtual sphere of radius 4.5 cm
