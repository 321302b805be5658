"""Dexonomy: dexterous grasps of every GRASP-taxonomy type, for any object and any hand.

The core defines records, stage interfaces, registries and the plugin contract; it knows no
hand, solver or file format by name. Everything concrete arrives through plugins registered
under the entry-point group ``dexonomy`` (see :mod:`dexonomy_core.hookspecs`).
"""

__version__ = "0.1.0"
