"""The one grasp-type resolver: every id form, groups, lists, order, duplicates and errors."""

from __future__ import annotations

import pytest

from dexonomy_core.errors import DexonomyError, TaxonomyError, UnknownNameError
from dexonomy_core.paths import bundled_dir
from dexonomy_core.taxonomy import (
    Taxonomy,
    UnknownGraspTypeError,
    default_taxonomy,
    load_taxonomy,
    resolve_grasp_type,
    resolve_grasp_types,
)

BUNDLED = bundled_dir("taxonomy") / "grasp_types.yaml"


@pytest.fixture(scope="module")
def tax() -> Taxonomy:
    return load_taxonomy([BUNDLED])


def slugs(spec: object, tax: Taxonomy) -> list[str]:
    return [t.slug for t in resolve_grasp_types(spec, tax)]  # type: ignore[arg-type]


@pytest.mark.parametrize(
    "grasp_id",
    [
        "17",
        "#17",
        " 17 ",
        "17_index_finger_extension",
        "17_Index_Finger_Extension",
        "Index Finger Extension",
        "index finger extension",
        "INDEX-FINGER-EXTENSION",
        "index_finger_extension",
    ],
)
def test_every_form_of_one_id(tax: Taxonomy, grasp_id: str) -> None:
    assert slugs(grasp_id, tax) == ["17_index_finger_extension"]
    assert resolve_grasp_type(grasp_id, tax).number == 17


def test_alias_and_hyphenated_names(tax: Taxonomy) -> None:
    assert slugs("Distal", tax) == ["19_distal_type"]
    assert slugs("Sphere 4-Finger", tax) == ["26_sphere_4_finger"]
    assert slugs("palmar", tax) == ["30_palmar"]
    assert slugs("palmar pinch", tax) == ["9_palmar_pinch"]


def test_fingertip_template_group(tax: Taxonomy) -> None:
    (ft,) = resolve_grasp_types("fingertip", tax)
    assert ft.slug == "fingertip" and ft.number is None
    assert slugs("Fingertip", tax) == ["fingertip"]


@pytest.mark.parametrize(("group", "count"), [("power", 15), ("intermediate", 6), ("precision", 12)])
def test_groups(tax: Taxonomy, group: str, count: int) -> None:
    found = resolve_grasp_types(group, tax)
    assert len(found) == count
    assert all(t.group == group for t in found)
    assert [t.number for t in found] == sorted(t.number for t in found)  # type: ignore[type-var]
    assert slugs(group.upper(), tax) == [t.slug for t in found]


def test_all_is_the_33_types_without_fingertip(tax: Taxonomy) -> None:
    found = resolve_grasp_types("all", tax)
    assert [t.number for t in found] == list(range(1, 34))
    assert "fingertip" not in [t.slug for t in found]
    assert slugs("all,fingertip", tax)[-1] == "fingertip"
    assert len(slugs("power,intermediate,precision", tax)) == 33


def test_lists_keep_order_and_drop_duplicates(tax: Taxonomy) -> None:
    assert slugs("1,2,fingertip", tax) == ["1_large_diameter", "2_small_diameter", "fingertip"]
    assert slugs("fingertip, 2 ,1", tax) == ["fingertip", "2_small_diameter", "1_large_diameter"]
    out = slugs("17,Index Finger Extension,power", tax)
    assert out[0] == "17_index_finger_extension"
    assert out.count("17_index_finger_extension") == 1
    assert len(out) == 15
    assert slugs(["1", "2,3", "1"], tax) == ["1_large_diameter", "2_small_diameter", "3_medium_wrap"]


def test_unknown_name_has_did_you_mean_and_the_valid_forms(tax: Taxonomy) -> None:
    with pytest.raises(UnknownGraspTypeError) as info:
        resolve_grasp_types("index finger extnsion", tax)
    err = info.value
    assert isinstance(err, UnknownNameError) and isinstance(err, TaxonomyError) and isinstance(err, KeyError)
    msg = str(err)
    assert "\n" not in msg
    assert "unknown grasp type 'index finger extnsion'" in msg
    assert "did you mean '17_index_finger_extension'" in msg
    for form in ("1–33", "1_large_diameter", "power, intermediate, precision, all", "fingertip"):
        assert form in msg
    assert "17_index_finger_extension" in err.valid and "fingertip" in err.valid


@pytest.mark.parametrize(
    ("bad", "suggestion"),
    [
        ("powr", "power"),
        ("tip pinsh", "24_tip_pinch"),
        ("16_index_finger_extension", "17_index_finger_extension"),
    ],
)
def test_did_you_mean(tax: Taxonomy, bad: str, suggestion: str) -> None:
    with pytest.raises(UnknownGraspTypeError, match=f"did you mean '{suggestion}'"):
        resolve_grasp_types(bad, tax)


def test_number_out_of_range(tax: Taxonomy) -> None:
    for bad in ("0", "34", "1,34"):
        with pytest.raises(UnknownGraspTypeError, match="numbers run 1–33"):
            resolve_grasp_types(bad, tax)


def test_nothing_like_it_lists_forms_without_a_guess(tax: Taxonomy) -> None:
    with pytest.raises(UnknownGraspTypeError) as info:
        resolve_grasp_types("zzzzzz", tax)
    assert "did you mean" not in str(info.value)
    assert "join several with commas" in str(info.value)


@pytest.mark.parametrize("bad", ["", "  ", "1,,2", "1,"])
def test_empty_ids(tax: Taxonomy, bad: str) -> None:
    with pytest.raises(TaxonomyError):
        resolve_grasp_types(bad, tax)


def test_single_resolver_refuses_groups(tax: Taxonomy) -> None:
    with pytest.raises(TaxonomyError, match="selects 15 grasp types"):
        resolve_grasp_type("power", tax)


def test_default_taxonomy_comes_from_the_plugin_hook() -> None:
    tax = default_taxonomy()
    assert len(tax.types) == 33
    assert tax.origins["17_index_finger_extension"].endswith("(plugin taxonomy_grasp)")
    assert default_taxonomy() is tax  # cached while the files are unchanged
    assert [t.slug for t in resolve_grasp_types("17")] == ["17_index_finger_extension"]
    assert issubclass(UnknownGraspTypeError, DexonomyError)


def test_template_file_names_split_into_type_and_variant(tax: Taxonomy) -> None:
    t, variant = tax.split_template_stem("fingertip_large")
    assert (t.slug, variant) == ("fingertip", "large")
    t, variant = tax.split_template_stem("17_index_finger_extension")
    assert (t.number, variant) == (17, "")
    t, variant = tax.split_template_stem("6_prismatic_4_finger_thin_v2")
    assert (t.number, variant) == (6, "thin_v2")
    # "1_large_diameter" must not be taken for a variant of a shorter slug, nor "17_..." for "1_..."
    assert tax.split_template_stem("1_large_diameter_x")[0].number == 1
    with pytest.raises(UnknownGraspTypeError, match="template name"):
        tax.split_template_stem("99_unknown")
    with pytest.raises(UnknownGraspTypeError):
        tax.split_template_stem("fingertipx")
