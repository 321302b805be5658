"""The bundled taxonomy/grasp_types.yaml: 33 GRASP types (Feix et al. 2016) + the fingertip group."""

from __future__ import annotations

from collections import Counter

import pytest

from dexonomy_core.paths import bundled_dir
from dexonomy_core.taxonomy import FINGERS, Taxonomy, load_taxonomy, snake_case

BUNDLED = bundled_dir("taxonomy") / "grasp_types.yaml"

# Group sizes of the GRASP taxonomy chart (Feix et al. 2016, the power / intermediate /
# precision columns), as listed type by type in ../shared/docs/TAXONOMY.md; see taxonomy/README.md.
FEIX_GROUP_COUNTS = {"power": 15, "intermediate": 6, "precision": 12}

# Palm-opposition types whose reference annotation has no palm contact (taxonomy/README.md).
PALM_VF_WITHOUT_PALM_CONTACT = {5, 11}


@pytest.fixture(scope="module")
def tax() -> Taxonomy:
    return load_taxonomy([BUNDLED])


def test_33_types_numbered_1_to_33(tax: Taxonomy) -> None:
    assert [t.number for t in tax.types] == list(range(1, 34))


def test_slugs_unique_and_derived_from_number_and_name(tax: Taxonomy) -> None:
    slugs = [t.slug for t in tax.entries]
    assert len(slugs) == len(set(slugs)) == 34
    for t in tax.types:
        assert t.slug == f"{t.number}_{snake_case(t.name)}"
    assert tax.types[16].slug == "17_index_finger_extension"
    assert tax.types[0].slug == "1_large_diameter"


def test_group_counts_match_the_taxonomy_chart(tax: Taxonomy) -> None:
    assert Counter(t.group for t in tax.types) == FEIX_GROUP_COUNTS


@pytest.mark.parametrize(
    ("number", "group", "opposition", "thumb", "vf1", "vf2"),
    [
        (1, "power", "palm", "abducted", "palm", "2-5"),
        (4, "power", "palm", "adducted", "palm", "2-5"),
        (9, "precision", "pad", "abducted", "1", "2"),
        (16, "intermediate", "side", "adducted", "1", "2"),
        (17, "power", "palm", "adducted", "palm", "3-5"),
        (18, "power", "pad", "abducted", "1", "2-5"),
        (20, "precision", "side", "abducted", "1", "3"),
        (22, "precision", "pad", "adducted", "1", "2-5"),
        (23, "intermediate", "side", "abducted", "2", "3"),
        (33, "precision", "pad", "abducted", "1", "2"),
    ],
)
def test_spot_checks_against_the_chart(
    tax: Taxonomy, number: int, group: str, opposition: str, thumb: str, vf1: str, vf2: str
) -> None:
    t = tax.types[number - 1]
    assert (t.group, t.opposition, t.thumb) == (group, opposition, thumb)
    assert t.virtual_fingers is not None
    assert (t.virtual_fingers.vf1, t.virtual_fingers.vf2) == (vf1, vf2)


def test_opposition_and_thumb_counts(tax: Taxonomy) -> None:
    assert Counter(t.opposition for t in tax.types) == {"palm": 10, "pad": 16, "side": 7}
    assert Counter(t.thumb for t in tax.types) == {"abducted": 22, "adducted": 11}


def test_every_virtual_finger_touches_the_object(tax: Taxonomy) -> None:
    """The contacts agree with the classification: each digit of VF1/VF2 is in contact, and a
    palm VF1 means palm contact except where the reference annotation differs (README)."""
    for t in tax.types:
        vf = t.virtual_fingers
        assert vf is not None
        for which in ("vf1", "vf2"):
            for digit in vf.digits(which):  # type: ignore[arg-type]
                assert FINGERS[digit - 1] in t.contacts.fingers, (t.slug, which, digit)
        if vf.vf1 == "palm":
            assert t.opposition == "palm", t.slug
            assert t.contacts.palm or t.number in PALM_VF_WITHOUT_PALM_CONTACT, t.slug
        else:
            assert t.opposition in ("pad", "side"), t.slug
    no_palm = {t.number for t in tax.types if t.opposition == "palm" and not t.contacts.palm}
    assert no_palm == PALM_VF_WITHOUT_PALM_CONTACT


def test_pad_opposition_is_thumb_against_fingers(tax: Taxonomy) -> None:
    for t in tax.types:
        if t.opposition == "pad":
            assert t.virtual_fingers is not None and t.virtual_fingers.vf1 == "1", t.slug
            assert "thumb" in t.contacts.fingers, t.slug


def test_fingertip_group_is_outside_the_taxonomy(tax: Taxonomy) -> None:
    (ft,) = tax.template_groups
    assert ft.slug == "fingertip" and ft.number is None and ft.group is None and not ft.in_taxonomy
    assert ft.contacts.fingers == FINGERS
    assert all(ft.contacts.phalanges(f) == ("distal",) for f in FINGERS)
    assert not ft.contacts.palm
    assert ft not in tax.types
