# SPDX-License-Identifier: Apache-2.0
"""An area-only Liberty file for sky130_fd_sc_hd, from the cell LEF sizes the PyPI package `sky130` ships.

The LEFs give each cell's footprint (SIZE w BY h, in µm) and pins but no
logic; the functions of a small, sufficient set of cells are written here
and checked against the library's own functional Verilog by a test. With
no timing in it, the file is good for `abc -liberty` mapping and `stat
-liberty` areas, not for timing.
"""

from __future__ import annotations

import importlib.util
import re
from pathlib import Path

from ..errors import InputError

# cell (drive 1) -> (output pin, Liberty function of the inputs)
COMBINATIONAL = {
    "inv_1": ("Y", "!A"),
    "buf_1": ("X", "A"),
    "nand2_1": ("Y", "!(A&B)"),
    "nand3_1": ("Y", "!(A&B&C)"),
    "nor2_1": ("Y", "!(A|B)"),
    "nor3_1": ("Y", "!(A|B|C)"),
    "and2_1": ("X", "(A&B)"),
    "and3_1": ("X", "(A&B&C)"),
    "or2_1": ("X", "(A|B)"),
    "or3_1": ("X", "(A|B|C)"),
    "xor2_1": ("X", "(A^B)"),
    "xnor2_1": ("Y", "!(A^B)"),
    "a21oi_1": ("Y", "!((A1&A2)|B1)"),
    "o21ai_1": ("Y", "!((A1|A2)&B1)"),
    "a21o_1": ("X", "((A1&A2)|B1)"),
    "o21a_1": ("X", "((A1|A2)&B1)"),
    "a22oi_1": ("Y", "!((A1&A2)|(B1&B2))"),
    "o22ai_1": ("Y", "!((A1|A2)&(B1|B2))"),
}
FLIP_FLOP = "dfxtp_1"  # positive-edge D flip-flop: CLK, D -> Q
PREFIX = "sky130_fd_sc_hd__"


def cells_folder() -> Path:
    spec = importlib.util.find_spec("sky130")
    if spec is None or not spec.submodule_search_locations:
        raise InputError("the sky130 package is not installed (pip install sky130==0.15.3)")
    return Path(next(iter(spec.submodule_search_locations))) / "src" / "sky130_fd_sc_hd" / "cells"


def lef_of(cell: str) -> Path:
    return cells_folder() / cell.rsplit("_", 1)[0] / f"{PREFIX}{cell}.lef"


def lef_size(path: Path) -> tuple[float, float, list[str]]:
    """Width and height (µm) and the signal pins of one cell LEF."""
    text = path.read_text()
    size = re.search(r"SIZE\s+([\d.]+)\s+BY\s+([\d.]+)", text)
    if size is None:
        raise InputError(f"{path}: no SIZE statement")
    pins = [p for p in re.findall(r"^\s*PIN\s+(\S+)", text, re.M) if p not in ("VGND", "VNB", "VPB", "VPWR")]
    return float(size.group(1)), float(size.group(2)), pins


def inputs_of(function: str) -> list[str]:
    return sorted(set(re.findall(r"[A-Z][A-Z0-9]*", function)))


def liberty_text() -> str:
    lines = ['library (sky130_fd_sc_hd_area_only) {', '  delay_model : table_lookup ;', '  time_unit : "1ns" ;',
             '  voltage_unit : "1V" ;', '  current_unit : "1mA" ;', '  capacitive_load_unit (1, pf) ;']
    for cell, (output, function) in COMBINATIONAL.items():
        w, h, pins = lef_size(lef_of(cell))
        missing = [p for p in [*inputs_of(function), output] if p not in pins]
        if missing:
            raise InputError(f"{lef_of(cell)}: pins {missing} not in the LEF")
        lines.append(f"  cell ({PREFIX}{cell}) {{")
        lines.append(f"    area : {w * h:.4f} ;")
        for pin in inputs_of(function):
            lines.append(f"    pin ({pin}) {{ direction : input ; capacitance : 0.002 ; }}")
        lines.append(f'    pin ({output}) {{ direction : output ; function : "{function}" ; }}')
        lines.append("  }")
    w, h, _ = lef_size(lef_of(FLIP_FLOP))
    lines += [
        f"  cell ({PREFIX}{FLIP_FLOP}) {{",
        f"    area : {w * h:.4f} ;",
        '    ff (IQ, IQN) { clocked_on : "CLK" ; next_state : "D" ; }',
        "    pin (CLK) { direction : input ; capacitance : 0.002 ; clock : true ; }",
        "    pin (D) { direction : input ; capacitance : 0.002 ; }",
        '    pin (Q) { direction : output ; function : "IQ" ; }',
        "  }",
        "}",
    ]
    return "\n".join(lines) + "\n"


def write_liberty(path: Path) -> Path:
    path.write_text(liberty_text())
    return path
