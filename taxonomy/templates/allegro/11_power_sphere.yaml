# Authored by tools/templates/author_allegro.py; review with `dexonomy templates check`.
schema_version: 1
hand: allegro
type: 11_power_sphere
joint_units: rad
joints: {ffj0: -0.128168, ffj1: 0.561226, ffj2: 0.214217, ffj3: 1.202669, mfj0: -0.317249, mfj1: 0.255845, mfj2: 0.602814,
  mfj3: 0.791246, rfj0: 0.03628, rfj1: 0.589541, rfj2: 0.257781, rfj3: 1.340592, thj0: 1.396, thj1: -0.059077, thj2: 1.004906,
  thj3: 0.078113}
contacts:
- link: ff_medial
  point: [0.0098, -0.01375, 0.011169]
  normal: [0.707086, -0.707127, 0.0]
- link: ff_tip
  point: [0.00889, -0.007972, 0.030188]
  normal: [0.740872, -0.664316, 0.098963]
- link: mf_medial
  point: [0.0098, 0.01375, 0.016762]
  normal: [0.707094, 0.707119, 0.0]
- link: mf_tip
  point: [0.011221, 0.004253, 0.023477]
  normal: [0.935101, 0.354382, 0.0]
- link: rf_medial
  point: [0.0098, 0.01375, 0.011306]
  normal: [0.707103, 0.707111, 0.0]
- link: rf_tip
  point: [0.007519, 0.009255, 0.030343]
  normal: [0.626569, 0.771286, 0.111928]
- link: th_tip
  point: [0.007782, 0.008875, 0.045161]
  normal: [0.648479, 0.739617, 0.180115]
- link: th_distal
  point: [0.0098, 0.01375, 0.0314]
  normal: [0.577348, 0.577347, 0.577356]
n_evo: 0
notes: distal and middle phalanges of index, middle and ring and the thumb round a virtual sphere of radius 4.5
  cm close to the palm
