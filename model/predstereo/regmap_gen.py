# SPDX-License-Identifier: Apache-2.0
"""Generate the register map's RTL decode constants and its docs tables from predstereo.regmap.

    python -m predstereo.regmap_gen          rewrite the generated blocks
    python -m predstereo.regmap_gen --check  exit 1 if a block differs (the test does the same)

Each target file holds the generated text between a BEGIN and an END marker line;
everything outside the markers is left alone. The docs tables go into docs/REGISTERS.md
and docs/INTERFACE.md (the contract), the same three tables with the same markers in each.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .errors import InputError
from .paths import REPO_ROOT
from .regmap import REGISTERS, SRAM_REGISTERS, TEXTURE_REGISTERS, Register

RTL_FILE = REPO_ROOT / "rtl" / "predstereo_regs.v"
SRAM_RTL_FILE = REPO_ROOT / "rtl" / "predstereo_sram_regs.v"
DOC_FILE = REPO_ROOT / "docs" / "REGISTERS.md"
INTERFACE_FILE = REPO_ROOT / "docs" / "INTERFACE.md"
RTL_MARKERS = ("  // BEGIN regmap: generated from model/predstereo/regmap.py (python -m predstereo.regmap_gen); do not edit",
               "  // END regmap")
DOC_MARKERS = ("<!-- BEGIN regmap: generated from model/predstereo/regmap.py (python -m predstereo.regmap_gen); do not edit -->",
               "<!-- END regmap -->")
TEXTURE_DOC_MARKERS = ("<!-- BEGIN regmap texture: generated from model/predstereo/regmap.py "
                       "(python -m predstereo.regmap_gen); do not edit -->",
                       "<!-- END regmap texture -->")
SRAM_DOC_MARKERS = ("<!-- BEGIN regmap sram: generated from model/predstereo/regmap.py (python -m predstereo.regmap_gen); do not edit -->",
                    "<!-- END regmap sram -->")
WORD_BITS = 10  # paddr[11:2]


def rtl_block(registers: tuple[Register, ...] = REGISTERS) -> str:
    """Word-index localparams: WORD_<NAME> for a register, WORD_<NAME>_FIRST/_LAST for an array."""
    lines = []
    for reg in registers:
        first = reg.address // 4
        if reg.count == 1:
            lines.append(f"  localparam [{WORD_BITS - 1}:0] WORD_{reg.name:<16} = {WORD_BITS}'d{first};  "
                         f"// {reg.address:#05x} {reg.access}")
        else:
            last = first + reg.count - 1
            lines.append(f"  localparam [{WORD_BITS - 1}:0] WORD_{reg.name + '_FIRST':<16} = {WORD_BITS}'d{first};  "
                         f"// {reg.address:#05x}, {reg.count} words, {reg.access}")
            lines.append(f"  localparam [{WORD_BITS - 1}:0] WORD_{reg.name + '_LAST':<16} = {WORD_BITS}'d{last};")
    return "\n".join(lines)


def doc_block(registers: tuple[Register, ...] = REGISTERS) -> str:
    rows = ["| address | name | access | content |", "|---|---|---|---|"]
    for reg in registers:
        if reg.count == 1:
            address, name = f"0x{reg.address:03X}", reg.name
        elif reg.name == "FEATURE":
            address, name = f"0x{reg.address:03X}–0x{reg.address + 4 * (reg.count - 1):03X}", f"FEATURE0..{reg.count - 1}"
        else:
            index = "i" if "NODE" in reg.name else "j"
            address, name = f"0x{reg.address:03X} + 4{index}", f"{reg.name}[{index}]"
        rows.append(f"| {address} | {name} | {reg.access} | {reg.content} |")
    return "\n".join(rows)


def split_at_markers(text: str, markers: tuple[str, str], path: Path) -> tuple[str, str, str]:
    """The text before the BEGIN marker, between the markers, and after the END marker."""
    begin, end = markers
    if begin not in text or end not in text.split(begin, 1)[1]:
        raise InputError(f"{path}: the generated-block markers are missing")
    head, rest = text.split(begin, 1)
    inner, tail = rest.split(end, 1)
    return head, inner, tail


def splice(text: str, markers: tuple[str, str], block: str, path: Path) -> str:
    begin, end = markers
    head, _, tail = split_at_markers(text, markers, path)
    return f"{head}{begin}\n{block}\n{end}{tail}"


def generated_text(path: Path, markers: tuple[str, str]) -> str:
    """What `path` holds between its markers, without the line breaks after BEGIN and before END."""
    _, inner, _ = split_at_markers(path.read_text(), markers, path)
    return inner.removeprefix("\n").removesuffix("\n")


def regs_rtl_block() -> str:
    """predstereo_regs.v decodes section 5's registers and, in a TEXTURE = 1 build, section 8's."""
    return rtl_block(REGISTERS + TEXTURE_REGISTERS)


def texture_doc_block() -> str:
    return doc_block(TEXTURE_REGISTERS)


def sram_rtl_block() -> str:
    return rtl_block(SRAM_REGISTERS)


def sram_doc_block() -> str:
    return doc_block(SRAM_REGISTERS)


TARGETS = ((RTL_FILE, RTL_MARKERS, regs_rtl_block), (DOC_FILE, DOC_MARKERS, doc_block),
           (SRAM_RTL_FILE, RTL_MARKERS, sram_rtl_block),
           (DOC_FILE, SRAM_DOC_MARKERS, sram_doc_block),
           (DOC_FILE, TEXTURE_DOC_MARKERS, texture_doc_block),
           (INTERFACE_FILE, DOC_MARKERS, doc_block),
           (INTERFACE_FILE, SRAM_DOC_MARKERS, sram_doc_block),
           (INTERFACE_FILE, TEXTURE_DOC_MARKERS, texture_doc_block))


def stale() -> list[Path]:
    """Files whose generated block differs from what the register map gives."""
    return [path for path, markers, make in TARGETS
            if splice(path.read_text(), markers, make(), path) != path.read_text()]


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="python -m predstereo.regmap_gen", description=__doc__.split("\n")[0])
    parser.add_argument("--check", action="store_true", help="exit 1 if a generated block is out of date; write nothing")
    args = parser.parse_args(argv)
    try:
        if args.check:
            out_of_date = stale()
            for path in out_of_date:
                print(f"{path}: the register map block is out of date (python -m predstereo.regmap_gen)", file=sys.stderr)
            return 1 if out_of_date else 0
        for path, markers, make in TARGETS:
            text = path.read_text()
            new = splice(text, markers, make(), path)
            if new != text:  # a file already current is not rewritten (its time stamp stays)
                path.write_text(new)
    except InputError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
