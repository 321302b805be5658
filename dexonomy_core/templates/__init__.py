"""Grasp templates: the YAML file format, contact placement, checks and the template library.

A template file lives at ``taxonomy/templates/<hand>/<slug>[_<variant>].yaml`` (or in any
folder a plugin registers through ``dexonomy_register_taxonomy``) and reads::

    schema_version: 1
    hand: allegro
    type: fingertip               # any id of the grasp-type resolver; must agree with the stem
    joint_units: rad              # or deg
    joints: {ffj0: 0.0, ffj1: 0.6, ...}   # every hand joint, by name
    contacts:                     # normals point OUT of the hand, toward the object
      - {link: ff_tip, point: [0.012, 0, 0.022], normal: [1, 0, 0]}   # explicit, link frame, metres
      - {link: th_tip, keypoint: th_tip_pad}                          # a keypoint of the hand
    n_evo: 0

Required-contact groups are derived from the fingers that carry contacts (and the palm only if
it carries one); they are never written by hand.
"""

from dexonomy_core.templates.fileformat import (
    TemplateContactSpec,
    TemplateFile,
    load_template,
    read_template_file,
    template_file_path,
    template_to_yaml,
)
from dexonomy_core.templates.geometry import (
    TemplateGeometry,
    check_template,
    expected_contact_groups,
    place_contact_on_pad,
    template_geometry,
)
from dexonomy_core.templates.library import TemplateLibrary

__all__ = [
    "TemplateContactSpec",
    "TemplateFile",
    "TemplateGeometry",
    "TemplateLibrary",
    "check_template",
    "expected_contact_groups",
    "load_template",
    "place_contact_on_pad",
    "read_template_file",
    "template_file_path",
    "template_geometry",
    "template_to_yaml",
]
