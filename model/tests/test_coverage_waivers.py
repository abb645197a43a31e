# SPDX-License-Identifier: Apache-2.0
"""The coverage waivers name whole signals and bit ranges: a one-bit control whose name merely
contains a waived word stays a hole, and a bit outside a waiver's range stays a hole."""

from __future__ import annotations

import pytest
from predstereo.verify.coverage import TOGGLE_WAIVERS, Point, Waiver, bit_ranges, explained, split_toggle


def toggle(file: str, name: str) -> Point:
    return Point("toggle", f"rtl/{file}.v", 1, name, 0)


@pytest.mark.parametrize("name", ["sums_valid:0->1", "line_has_pixels:1->0", "snap_valid:0->1"])
def test_one_bit_controls_are_not_waived_as_sums(name: str) -> None:
    assert explained(toggle("predstereo_frame_acc", name)) == ""


def test_a_bit_below_the_range_stays_a_hole() -> None:
    assert explained(toggle("predstereo_frame_count", "count_q[20]:0->1"))
    assert explained(toggle("predstereo_frame_count", "count_q[3]:0->1")) == ""


def test_strided_ranges() -> None:
    waiver = Waiver("m", "conf_leaves", "7::8", "why")
    assert [b for b in range(32) if waiver.covers("m", "conf_leaves", b)] == [7, 15, 23, 31]
    assert not waiver.covers("m", "conf_leaves", None)  # a range never waives a one-bit signal
    assert Waiver("m", "x", "5:10,23", "why").covers("m", "x", 23)
    assert not Waiver("m", "x", "5:10,23", "why").covers("m", "x", 10)


def test_names_match_whole() -> None:
    assert not Waiver("predstereo_top", "pixels", "14:", "why").covers("predstereo_top", "feat_pixels_q", 20)
    assert not Waiver("predstereo_top", "pixels", "all", "why").covers("predstereo_topx", "pixels", None)


def test_every_waiver_parses() -> None:
    for waiver in TOGGLE_WAIVERS:
        waiver.indices()


def test_helpers() -> None:
    assert split_toggle("g_level[2].node[58]:0->1") == ("g_level[2].node", 58)
    assert split_toggle("valid:1->0") == ("valid", None)
    assert bit_ranges([0, 1, 2, 5, 5]) == "0-2, 5"
    assert bit_ranges([None]) == "-"
