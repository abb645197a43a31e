# SPDX-License-Identifier: Apache-2.0
"""The register map is written once (predstereo.regmap): the RTL decode and the docs tables (docs/REGISTERS.md
and the contract, docs/INTERFACE.md) are generated from it, and SPEC's own table must list the same registers
at the same addresses."""

from __future__ import annotations

import itertools
import re

import pytest
from predstereo import regmap
from predstereo.paths import REPO_ROOT
from predstereo.regmap_gen import (
    DOC_FILE,
    DOC_MARKERS,
    INTERFACE_FILE,
    RTL_FILE,
    SRAM_DOC_MARKERS,
    SRAM_RTL_FILE,
    doc_block,
    generated_text,
    stale,
)

SPEC = REPO_ROOT.parent / "shared" / "SPEC.md"


def test_generated_blocks_are_current() -> None:
    assert stale() == [], "run python -m predstereo.regmap_gen"


@pytest.mark.parametrize(("markers", "registers"), [(DOC_MARKERS, regmap.REGISTERS), (SRAM_DOC_MARKERS, regmap.SRAM_REGISTERS)],
                         ids=["top", "sram_top"])
def test_interface_register_tables_match_the_map(markers: tuple[str, str], registers: tuple) -> None:
    """docs/INTERFACE.md, the contract a clone carries, shows the register map regmap.py gives (a hand edit fails)."""
    assert generated_text(INTERFACE_FILE, markers) == doc_block(registers), "run python -m predstereo.regmap_gen"


@pytest.mark.parametrize(("rtl", "registers"), [(RTL_FILE, regmap.REGISTERS), (SRAM_RTL_FILE, regmap.SRAM_REGISTERS)],
                         ids=["regs", "sram_regs"])
def test_rtl_decodes_every_word_of_the_map(rtl: object, registers: tuple) -> None:
    """The RTL's constants equal the map's word addresses (a hand edit inside the block fails here too)."""
    words = dict(re.findall(r"localparam \[9:0\] (WORD_\w+)\s*=\s*10'd(\d+);", rtl.read_text()))
    for reg in registers:
        if reg.count == 1:
            assert int(words[f"WORD_{reg.name}"]) == reg.address // 4
        else:
            assert int(words[f"WORD_{reg.name}_FIRST"]) == reg.address // 4
            assert int(words[f"WORD_{reg.name}_LAST"]) == reg.address // 4 + reg.count - 1


def test_map_is_in_spec_order_without_overlaps() -> None:
    spans = [(r.address, r.address + 4 * r.count) for r in regmap.REGISTERS]
    assert spans == sorted(spans)
    assert all(end <= start for (_, end), (start, _) in itertools.pairwise(spans))
    assert regmap.CTRL == 0x008 and regmap.FEATURE0 == 0x020 and regmap.CONF_LEAF == 0x280


@pytest.mark.skipif(not SPEC.is_file(), reason="SPEC.md lies beside the repository only in the developers' workspace")
def test_spec_table_matches_the_map() -> None:
    section = SPEC.read_text().split("## 5.", 1)[1].split("\n## ", 1)[0]
    rows = re.findall(r"^\| (0x[0-9A-Fa-f]{3})[^|]*\| (\w+)", section, flags=re.M)
    spec = [(int(address, 16), name.rstrip("0123456789")) for address, name in rows]
    ours = [(r.address, r.name) for r in regmap.REGISTERS]
    assert spec == ours, f"SPEC {spec} != regmap {ours}"


@pytest.mark.skipif(not SPEC.is_file(), reason="SPEC.md lies beside the repository only in the developers' workspace")
def test_spec_sram_table_matches_the_map() -> None:
    """Section 7's table of what predstereo_sram_top adds, names and bits."""
    section = SPEC.read_text().split("## 7.", 1)[1].split("\n## ", 1)[0].split("`predstereo_sram_top` adds", 1)[1]
    rows = re.findall(r"^\| (0x[0-9A-Fa-f]{3}) \| (\w+) \| [^|]+ \| ([^|]+) \|", section, flags=re.M)
    assert [(int(a, 16), n) for a, n, _ in rows] == [(r.address, r.name) for r in regmap.SRAM_REGISTERS]
    bits = {n: re.findall(r"bit(\d)", content) for _, n, content in rows}
    assert bits["CTRL"] == [str(regmap.CTRL_START.bit_length() - 1)]
    assert bits["STATUS"] == [str(regmap.STATUS_READER_BUSY.bit_length() - 1), str(regmap.STATUS_START_IGNORED.bit_length() - 1)]


def test_sram_addresses_are_free_in_section_5() -> None:
    """predstereo_sram_top's new words are unmapped in predstereo_top (the wrapper relies on it)."""
    plain = set(regmap.mapped_addresses())
    new = set(regmap.mapped_addresses(sram=True)) - plain
    assert new == {regmap.SRAM_LEFT_BASE, regmap.SRAM_RIGHT_BASE, regmap.SRAM_LINES}


def test_docs_table_lists_every_register() -> None:
    text = DOC_FILE.read_text()
    for reg in regmap.REGISTERS + regmap.SRAM_REGISTERS:
        assert f"0x{reg.address:03X}" in text, reg.name
