# The GRASP taxonomy (Feix, Romero, Schmiedmayer, Dollar, Kragic: "The GRASP Taxonomy of Human
# Grasp Types", IEEE Trans. Human-Machine Systems 46(1):66-77, 2016), as the Dexonomy pipeline
# uses it. Schema: dexonomy_core/taxonomy/schema.py; sources, choices and disagreements:
# taxonomy/README.md.
#
# Each numbered type:
#   number, slug (<number>_<snake_case name>), name, aliases (other names accepted by the resolver)
#   group            power | intermediate | precision      (Feix's "type")
#   opposition       palm | pad | side
#   thumb            abducted | adducted                   (position of the thumb carpometacarpal joint)
#   virtual_fingers  vf1 / vf2: "palm" or digits, 1 = thumb, 2 = index ... 5 = little ("2-5" = index to little)
#   contacts         what the hand is expected to touch the object with: palm (bool) and, per finger,
#                    the phalanges (distal, middle, proximal, metacarpal). Taken from the Dexonomy
#                    authors' Shadow-hand reference annotation (the "reference:" comment, in the
#                    notation of ../shared/docs/TAXONOMY.md): a guide for authoring templates, not a
#                    rule; each hand has its own links.
#
# template_groups: selectable groups of templates that are NOT taxonomy types (no number, no
# group / opposition / thumb); `all` does not include them.
schema_version: 1
source: >-
  Feix T., Romero J., Schmiedmayer H.-B., Dollar A. M., Kragic D., The GRASP Taxonomy of Human
  Grasp Types, IEEE THMS 46(1), 2016 (classification); Dexonomy (RSS 2025) Shadow reference
  annotation (contacts)

types:
  - number: 1
    slug: 1_large_diameter
    name: Large Diameter
    group: power
    opposition: palm
    thumb: abducted
    virtual_fingers: {vf1: "palm", vf2: "2-5"}
    contacts:  # reference: palm, I/M/R/L d m p, L mc, T d m
      palm: true
      thumb: [distal, middle]
      index: [distal, middle, proximal]
      middle: [distal, middle, proximal]
      ring: [distal, middle, proximal]
      little: [distal, middle, proximal, metacarpal]

  - number: 2
    slug: 2_small_diameter
    name: Small Diameter
    group: power
    opposition: palm
    thumb: abducted
    virtual_fingers: {vf1: "palm", vf2: "2-5"}
    contacts:  # reference: palm, I/M/R/L d m p
      palm: true
      index: [distal, middle, proximal]
      middle: [distal, middle, proximal]
      ring: [distal, middle, proximal]
      little: [distal, middle, proximal]

  - number: 3
    slug: 3_medium_wrap
    name: Medium Wrap
    group: power
    opposition: palm
    thumb: abducted
    virtual_fingers: {vf1: "palm", vf2: "2-5"}
    contacts:  # reference: palm, I/M/R/L d m p, T d
      palm: true
      thumb: [distal]
      index: [distal, middle, proximal]
      middle: [distal, middle, proximal]
      ring: [distal, middle, proximal]
      little: [distal, middle, proximal]

  - number: 4
    slug: 4_adducted_thumb
    name: Adducted Thumb
    group: power
    opposition: palm
    thumb: adducted
    virtual_fingers: {vf1: "palm", vf2: "2-5"}
    contacts:  # reference: palm, I/M/R/L d p, L mc, T d
      palm: true
      thumb: [distal]
      index: [distal, proximal]
      middle: [distal, proximal]
      ring: [distal, proximal]
      little: [distal, proximal, metacarpal]

  - number: 5
    slug: 5_light_tool
    name: Light Tool
    group: power
    opposition: palm
    thumb: adducted
    virtual_fingers: {vf1: "palm", vf2: "2-5"}
    contacts:  # reference: I/M/R/L d m p, T d
      palm: false
      thumb: [distal]
      index: [distal, middle, proximal]
      middle: [distal, middle, proximal]
      ring: [distal, middle, proximal]
      little: [distal, middle, proximal]
    notes: palm opposition, but the reference annotation has no palm contact

  - number: 6
    slug: 6_prismatic_4_finger
    name: Prismatic 4 Finger
    group: precision
    opposition: pad
    thumb: abducted
    virtual_fingers: {vf1: "1", vf2: "2-5"}
    contacts:  # reference: I/M/R/L d, T d
      palm: false
      thumb: [distal]
      index: [distal]
      middle: [distal]
      ring: [distal]
      little: [distal]

  - number: 7
    slug: 7_prismatic_3_finger
    name: Prismatic 3 Finger
    group: precision
    opposition: pad
    thumb: abducted
    virtual_fingers: {vf1: "1", vf2: "2-4"}
    contacts:  # reference: I/M/R d, T d
      palm: false
      thumb: [distal]
      index: [distal]
      middle: [distal]
      ring: [distal]

  - number: 8
    slug: 8_prismatic_2_finger
    name: Prismatic 2 Finger
    group: precision
    opposition: pad
    thumb: abducted
    virtual_fingers: {vf1: "1", vf2: "2-3"}
    contacts:  # reference: I/M d, T d
      palm: false
      thumb: [distal]
      index: [distal]
      middle: [distal]

  - number: 9
    slug: 9_palmar_pinch
    name: Palmar Pinch
    group: precision
    opposition: pad
    thumb: abducted
    virtual_fingers: {vf1: "1", vf2: "2"}
    contacts:  # reference: I d, T d
      palm: false
      thumb: [distal]
      index: [distal]

  - number: 10
    slug: 10_power_disk
    name: Power Disk
    group: power
    opposition: palm
    thumb: abducted
    virtual_fingers: {vf1: "palm", vf2: "2-5"}
    contacts:  # reference: palm, I/M/R/L d m, T d m
      palm: true
      thumb: [distal, middle]
      index: [distal, middle]
      middle: [distal, middle]
      ring: [distal, middle]
      little: [distal, middle]

  - number: 11
    slug: 11_power_sphere
    name: Power Sphere
    group: power
    opposition: palm
    thumb: abducted
    virtual_fingers: {vf1: "palm", vf2: "2-5"}
    contacts:  # reference: I/M/R/L d m, T d m
      palm: false
      thumb: [distal, middle]
      index: [distal, middle]
      middle: [distal, middle]
      ring: [distal, middle]
      little: [distal, middle]
    notes: palm opposition, but the reference annotation has no palm contact

  - number: 12
    slug: 12_precision_disk
    name: Precision Disk
    group: precision
    opposition: pad
    thumb: abducted
    virtual_fingers: {vf1: "1", vf2: "2-5"}
    contacts:  # reference: palm, I/M/R/L d, T d m
      palm: true
      thumb: [distal, middle]
      index: [distal]
      middle: [distal]
      ring: [distal]
      little: [distal]

  - number: 13
    slug: 13_precision_sphere
    name: Precision Sphere
    group: precision
    opposition: pad
    thumb: abducted
    virtual_fingers: {vf1: "1", vf2: "2-5"}
    contacts:  # reference: I/M/R/L d, T d
      palm: false
      thumb: [distal]
      index: [distal]
      middle: [distal]
      ring: [distal]
      little: [distal]

  - number: 14
    slug: 14_tripod
    name: Tripod
    group: precision
    opposition: pad
    thumb: abducted
    virtual_fingers: {vf1: "1", vf2: "2-3"}
    contacts:  # reference: I/M d, T d
      palm: false
      thumb: [distal]
      index: [distal]
      middle: [distal]

  - number: 15
    slug: 15_fixed_hook
    name: Fixed Hook
    group: power
    opposition: palm
    thumb: adducted
    virtual_fingers: {vf1: "palm", vf2: "2-5"}
    contacts:  # reference: palm, I/M/R/L d m p, T m
      palm: true
      thumb: [middle]
      index: [distal, middle, proximal]
      middle: [distal, middle, proximal]
      ring: [distal, middle, proximal]
      little: [distal, middle, proximal]

  - number: 16
    slug: 16_lateral
    name: Lateral
    group: intermediate
    opposition: side
    thumb: adducted
    virtual_fingers: {vf1: "1", vf2: "2"}
    contacts:  # reference: I m, T d
      palm: false
      thumb: [distal]
      index: [middle]

  - number: 17
    slug: 17_index_finger_extension
    name: Index Finger Extension
    group: power
    opposition: palm
    thumb: adducted
    virtual_fingers: {vf1: "palm", vf2: "3-5"}
    contacts:  # reference: palm, I d m p, M/R/L d p, L mc, T d
      palm: true
      thumb: [distal]
      index: [distal, middle, proximal]
      middle: [distal, proximal]
      ring: [distal, proximal]
      little: [distal, proximal, metacarpal]
    notes: the extended index finger lies along the object and is not part of VF2

  - number: 18
    slug: 18_extension_type
    name: Extension Type
    group: power
    opposition: pad
    thumb: abducted
    virtual_fingers: {vf1: "1", vf2: "2-5"}
    contacts:  # reference: palm, I/M/R/L d, T d m
      palm: true
      thumb: [distal, middle]
      index: [distal]
      middle: [distal]
      ring: [distal]
      little: [distal]

  - number: 19
    slug: 19_distal_type
    name: Distal Type
    aliases: [Distal]
    group: power
    opposition: pad
    thumb: abducted
    virtual_fingers: {vf1: "1", vf2: "2-5"}
    contacts:  # reference: I m, M/R/L d p, T m
      palm: false
      thumb: [middle]
      index: [middle]
      middle: [distal, proximal]
      ring: [distal, proximal]
      little: [distal, proximal]
    notes: left out of the Dexonomy dataset (specific to scissors)

  - number: 20
    slug: 20_writing_tripod
    name: Writing Tripod
    group: precision
    opposition: side
    thumb: abducted
    virtual_fingers: {vf1: "1", vf2: "3"}
    contacts:  # reference: palm, I d, M m, T d
      palm: true
      thumb: [distal]
      index: [distal]
      middle: [middle]

  - number: 21
    slug: 21_tripod_variation
    name: Tripod Variation
    group: intermediate
    opposition: side
    thumb: adducted
    virtual_fingers: {vf1: "1", vf2: "3-4"}
    contacts:  # reference: palm, I/M/R d, T d
      palm: true
      thumb: [distal]
      index: [distal]
      middle: [distal]
      ring: [distal]
    notes: left out of the Dexonomy dataset (specific to chopsticks)

  - number: 22
    slug: 22_parallel_extension
    name: Parallel Extension
    group: precision
    opposition: pad
    thumb: adducted
    virtual_fingers: {vf1: "1", vf2: "2-5"}
    contacts:  # reference: palm, I/M/R/L d m, T d m
      palm: true
      thumb: [distal, middle]
      index: [distal, middle]
      middle: [distal, middle]
      ring: [distal, middle]
      little: [distal, middle]

  - number: 23
    slug: 23_adduction_grip
    name: Adduction Grip
    group: intermediate
    opposition: side
    thumb: abducted
    virtual_fingers: {vf1: "2", vf2: "3"}
    contacts:  # reference: I d m, M d m
      palm: false
      index: [distal, middle]
      middle: [distal, middle]

  - number: 24
    slug: 24_tip_pinch
    name: Tip Pinch
    group: precision
    opposition: pad
    thumb: abducted
    virtual_fingers: {vf1: "1", vf2: "2"}
    contacts:  # reference: I d, T d
      palm: false
      thumb: [distal]
      index: [distal]

  - number: 25
    slug: 25_lateral_tripod
    name: Lateral Tripod
    group: intermediate
    opposition: side
    thumb: adducted
    virtual_fingers: {vf1: "1", vf2: "3"}
    contacts:  # reference: I d, M m, T d
      palm: false
      thumb: [distal]
      index: [distal]
      middle: [middle]

  - number: 26
    slug: 26_sphere_4_finger
    name: Sphere 4 Finger
    group: power
    opposition: pad
    thumb: abducted
    virtual_fingers: {vf1: "1", vf2: "2-5"}
    contacts:  # reference: palm, I/M/R/L d m p, T d m
      palm: true
      thumb: [distal, middle]
      index: [distal, middle, proximal]
      middle: [distal, middle, proximal]
      ring: [distal, middle, proximal]
      little: [distal, middle, proximal]

  - number: 27
    slug: 27_quadpod
    name: Quadpod
    group: precision
    opposition: pad
    thumb: abducted
    virtual_fingers: {vf1: "1", vf2: "2-4"}
    contacts:  # reference: I/M/R d, T d
      palm: false
      thumb: [distal]
      index: [distal]
      middle: [distal]
      ring: [distal]

  - number: 28
    slug: 28_sphere_3_finger
    name: Sphere 3 Finger
    group: power
    opposition: pad
    thumb: abducted
    virtual_fingers: {vf1: "1", vf2: "2-4"}
    contacts:  # reference: palm, I/M/R d m p, T d m
      palm: true
      thumb: [distal, middle]
      index: [distal, middle, proximal]
      middle: [distal, middle, proximal]
      ring: [distal, middle, proximal]

  - number: 29
    slug: 29_stick
    name: Stick
    group: intermediate
    opposition: side
    thumb: adducted
    virtual_fingers: {vf1: "1", vf2: "2"}
    contacts:  # reference: palm, I p, M/R/L d m p, L mc, T d
      palm: true
      thumb: [distal]
      index: [proximal]
      middle: [distal, middle, proximal]
      ring: [distal, middle, proximal]
      little: [distal, middle, proximal, metacarpal]

  - number: 30
    slug: 30_palmar
    name: Palmar
    group: power
    opposition: palm
    thumb: adducted
    virtual_fingers: {vf1: "palm", vf2: "2-5"}
    contacts:  # reference: palm, I/M/R/L d m p, T d m
      palm: true
      thumb: [distal, middle]
      index: [distal, middle, proximal]
      middle: [distal, middle, proximal]
      ring: [distal, middle, proximal]
      little: [distal, middle, proximal]

  - number: 31
    slug: 31_ring
    name: Ring
    group: power
    opposition: pad
    thumb: abducted
    virtual_fingers: {vf1: "1", vf2: "2"}
    contacts:  # reference: palm, I d m p, M p, T d m
      palm: true
      thumb: [distal, middle]
      index: [distal, middle, proximal]
      middle: [proximal]

  - number: 32
    slug: 32_ventral
    name: Ventral
    group: intermediate
    opposition: side
    thumb: adducted
    virtual_fingers: {vf1: "1", vf2: "2"}
    contacts:  # reference: palm, I m, M/R/L d, L mc, T d
      palm: true
      thumb: [distal]
      index: [middle]
      middle: [distal]
      ring: [distal]
      little: [distal, metacarpal]

  - number: 33
    slug: 33_inferior_pincer
    name: Inferior Pincer
    group: precision
    opposition: pad
    thumb: abducted
    virtual_fingers: {vf1: "1", vf2: "2"}
    contacts:  # reference: I d m, T d m
      palm: false
      thumb: [distal, middle]
      index: [distal, middle]


template_groups:
  - slug: fingertip
    name: Fingertip
    contacts:  # reference: T/I/M/R/L d (templates fingertip_large, fingertip_middle)
      palm: false
      thumb: [distal]
      index: [distal]
      middle: [distal]
      ring: [distal]
      little: [distal]
    notes: >-
      fingertip-only grasps with every finger's distal link, the grasps of the paper's
      type-unaware comparison; outside the taxonomy
