"""The authoring input languages (dexonomy_core.templates.authoring): contacts, IK targets, points."""

from __future__ import annotations

import numpy as np
import pytest

from dexonomy_core.errors import ConfigError
from dexonomy_core.templates.authoring import ContactSpec, parse_contacts, parse_ik_targets, parse_point


def test_contacts_in_every_form_with_or_without_spaces() -> None:
    assert parse_contacts(
        "ff_tip, mf_tip:mf_tip_pad , th_tip@0.005, 0.009,-4e-3/0,1,0, rf_tip@.01,0,0.02"
    ) == [
        ContactSpec("ff_tip"),
        ContactSpec("mf_tip", keypoint="mf_tip_pad"),
        ContactSpec("th_tip", point=(0.005, 0.009, -0.004), normal=(0.0, 1.0, 0.0)),
        ContactSpec("rf_tip", point=(0.01, 0.0, 0.02)),
    ]


@pytest.mark.parametrize(
    ("text", "unread"),
    [
        ("ff_tip@0.1,0", "ff_tip@0.1,0"),
        ("ff_tip;mf_tip", "ff_tip;mf_tip"),
        ("ff_tip,2tip", "2tip"),
        ("", None),
    ],
)
def test_a_contact_list_that_does_not_parse_says_where(text: str, unread: str | None) -> None:
    with pytest.raises(ConfigError) as err:
        parse_contacts(text)
    assert (f"cannot read {unread!r}" if unread else "no contacts given") in str(err.value)


def test_ik_targets_and_points() -> None:
    targets = parse_ik_targets("th_tip_pad=0.05,0.02,0.03; ff_tip = 0.1,0,0.08")
    assert set(targets) == {"th_tip_pad", "ff_tip"}
    np.testing.assert_allclose(targets["ff_tip"], [0.1, 0, 0.08])
    for bad in ("th_tip_pad", "th_tip_pad=0.1,0", "th_tip_pad=a,b,c", "th_tip_pad=nan,0,0", ";"):
        with pytest.raises(ConfigError):
            parse_ik_targets(bad)
    with pytest.raises(ConfigError, match="--towards '1,2' is not x,y,z"):
        parse_point("1,2", "--towards")
