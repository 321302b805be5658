"""Grasp-types files: schema errors are one line naming file and field; plugins add types."""

from __future__ import annotations

from pathlib import Path
from types import SimpleNamespace

import pytest

from dexonomy_core.errors import TaxonomyError
from dexonomy_core.hookspecs import hookimpl
from dexonomy_core.paths import bundled_dir
from dexonomy_core.plugins import collect_registries, new_plugin_manager
from dexonomy_core.registries import TaxonomyRegistry
from dexonomy_core.taxonomy import Taxonomy, load_taxonomy, load_types_file, resolve_grasp_types

BUNDLED = bundled_dir("taxonomy") / "grasp_types.yaml"
TEXT = BUNDLED.read_text(encoding="utf-8")

EXTRA = """\
schema_version: 1
source: a test plugin
types:
  - number: 34
    slug: 34_mug_handle
    name: Mug Handle
    group: power
    opposition: palm
    thumb: adducted
    virtual_fingers: {vf1: palm, vf2: "2-3"}
    contacts:
      palm: true
      index: [proximal]
      middle: [proximal]
template_groups:
  - slug: pinch_only
    name: Pinch Only
    contacts:
      thumb: [distal]
      index: [distal]
"""


def broken(tmp_path: Path, old: str, new: str, count: int = 1) -> Path:
    assert old in TEXT, old
    path = tmp_path / "grasp_types.yaml"
    path.write_text(TEXT.replace(old, new, count), encoding="utf-8")
    return path


def error_of(path: Path) -> str:
    with pytest.raises(TaxonomyError) as info:
        load_types_file(path)
    msg = str(info.value)
    assert "\n" not in msg, msg
    assert msg.startswith(f"{path}: "), msg
    return msg


def test_bundled_file_is_valid() -> None:
    parsed = load_types_file(BUNDLED)
    assert len(parsed.types) == 33 and len(parsed.template_groups) == 1
    assert "Feix" in parsed.source


def test_bad_value_names_the_type_and_field(tmp_path: Path) -> None:
    path = broken(
        tmp_path,
        "    name: Lateral\n    group: intermediate\n",
        "    name: Lateral\n    group: intermediat\n",
    )
    msg = error_of(path)
    assert "types[15] (16_lateral).group" in msg and "'intermediat'" in msg


def test_unknown_key_lists_the_allowed_keys(tmp_path: Path) -> None:
    msg = error_of(broken(tmp_path, "    name: Lateral\n", "    name: Lateral\n    colour: red\n"))
    assert "types[15] (16_lateral).colour: unknown key 'colour'" in msg
    assert "allowed: number, slug, name" in msg


def test_unknown_key_inside_contacts(tmp_path: Path) -> None:
    msg = error_of(broken(tmp_path, "      thumb: [distal, middle]\n", "      thum: [distal, middle]\n"))
    assert "types[0] (1_large_diameter).contacts.thum: unknown key 'thum'" in msg
    assert "allowed: palm, thumb, index, middle, ring, little" in msg


def test_missing_field(tmp_path: Path) -> None:
    msg = error_of(broken(tmp_path, "    name: Tripod\n", ""))
    assert "types[13] (14_tripod).name: missing required field 'name'" in msg


def test_misspelled_phalanx(tmp_path: Path) -> None:
    msg = error_of(broken(tmp_path, "index: [distal, middle, proximal]", "index: [distal, midle, proximal]"))
    assert "contacts.index[1]" in msg and "'midle'" in msg


def test_slug_must_follow_number_and_name(tmp_path: Path) -> None:
    msg = error_of(broken(tmp_path, "slug: 9_palmar_pinch", "slug: 9_palmar"))
    assert "types[8] (9_palmar)" in msg and "should be '9_palmar_pinch'" in msg


def test_bad_virtual_finger(tmp_path: Path) -> None:
    msg = error_of(broken(tmp_path, 'vf2: "2-3"', 'vf2: "2-7"'))
    assert "virtual_fingers.vf2" in msg and "'2-7'" in msg


def test_numbered_type_needs_its_classification(tmp_path: Path) -> None:
    msg = error_of(broken(tmp_path, "    opposition: side\n", "", 1))
    assert "types[15] (16_lateral)" in msg and "needs opposition" in msg


def test_yaml_syntax_error_gives_the_line(tmp_path: Path) -> None:
    path = broken(tmp_path, "  - number: 3\n", "  - number: 3\n   oops: [\n")
    msg = error_of(path)
    assert "YAML syntax error at line" in msg


def test_missing_file(tmp_path: Path) -> None:
    msg = error_of(tmp_path / "nope.yaml")
    assert "cannot read" in msg


def test_a_plugin_file_adds_types(tmp_path: Path) -> None:
    extra = tmp_path / "extra.yaml"
    extra.write_text(EXTRA, encoding="utf-8")
    tax = load_taxonomy([(BUNDLED, "taxonomy_grasp"), (extra, "mugs")])
    assert [t.slug for t in resolve_grasp_types("34,pinch only", tax)] == ["34_mug_handle", "pinch_only"]
    assert len(resolve_grasp_types("all", tax)) == 34
    assert resolve_grasp_types("power", tax)[-1].slug == "34_mug_handle"
    assert [t.slug for t in tax.template_groups] == ["fingertip", "pinch_only"]
    assert tax.origins["34_mug_handle"] == f"{extra}: types[0] (plugin mugs)"


def test_a_number_defined_twice_names_both_files(tmp_path: Path) -> None:
    extra = tmp_path / "extra.yaml"
    extra.write_text(
        EXTRA.replace("number: 34\n    slug: 34_mug_handle", "number: 17\n    slug: 17_mug_handle")
    )
    with pytest.raises(TaxonomyError) as info:
        load_taxonomy([(BUNDLED, "taxonomy_grasp"), (extra, "mugs")])
    msg = str(info.value)
    assert "grasp type number 17 is defined twice" in msg
    assert str(BUNDLED) in msg and str(extra) in msg and "plugin mugs" in msg


def test_a_slug_or_name_defined_twice_names_both_files(tmp_path: Path) -> None:
    extra = tmp_path / "extra.yaml"
    extra.write_text(
        EXTRA.replace("slug: pinch_only\n    name: Pinch Only", "slug: fingertip\n    name: Fingertip")
    )
    with pytest.raises(TaxonomyError, match="slug 'fingertip' is defined twice") as info:
        load_taxonomy([BUNDLED, extra])
    assert str(extra) in str(info.value)
    extra.write_text(
        EXTRA.replace(
            "slug: pinch_only\n    name: Pinch Only", "slug: tip\n    name: Tip\n    aliases: [Tripod]"
        )
    )
    with pytest.raises(TaxonomyError, match="alias 'tripod' is defined twice"):
        load_taxonomy([BUNDLED, extra])


def test_selector_words_are_reserved(tmp_path: Path) -> None:
    extra = tmp_path / "extra.yaml"
    extra.write_text(EXTRA.replace("slug: pinch_only\n    name: Pinch Only", "slug: all\n    name: All"))
    with pytest.raises(TaxonomyError, match="'all' is a selector word"):
        load_types_file(extra)


def test_types_registered_through_the_hook(tmp_path: Path) -> None:
    """A plugin object registered on a real plugin manager contributes its file."""
    extra = tmp_path / "extra.yaml"
    extra.write_text(EXTRA, encoding="utf-8")

    @hookimpl
    def dexonomy_register_taxonomy(registry: TaxonomyRegistry) -> None:
        registry.add_types_file(extra)

    pm = new_plugin_manager()
    pm.register(SimpleNamespace(dexonomy_register_taxonomy=dexonomy_register_taxonomy), name="mugs")
    regs = collect_registries(pm)
    sources = [(e.item, e.source) for e in regs.taxonomy.types_files]
    assert (BUNDLED, "taxonomy_grasp") in sources and (extra, "mugs") in sources
    assert [e.item for e in regs.taxonomy.template_dirs if e.source == "taxonomy_grasp"] == [
        bundled_dir("taxonomy") / "templates"
    ]
    tax = Taxonomy.assemble(sources)
    assert resolve_grasp_types("34", tax)[0].name == "Mug Handle"
