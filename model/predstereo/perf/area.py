# SPDX-License-Identifier: Apache-2.0
"""`make area`: cells, transistor estimates and µm² per module and for the whole block.

Writes reports/area.json and reports/area.md. Generic Yosys synthesis gives
cell counts and `stat -tech cmos` transistor estimates; mapping to the OSU
0.18 µm cells (with OpenSTA for a clock estimate) and to sky130_fd_sc_hd
(area-only liberty from the LEF sizes) gives areas.
"""

from __future__ import annotations

import argparse
import json
import shutil
import sys
from pathlib import Path

from ..errors import InputError
from ..paths import REPO_ROOT
from .only import only_names
from .sky130_liberty import write_liberty
from .synth import OSU018_LIB, SYNTH_DIR, prepare, sta_fmax, synthesize

ROM = '"rtl/init/product8x8.mem"'
MODULES = {
    # Table 4's rows, as this design splits them.
    "brightness: one 21x8 adder tree": ("predstereo_adder_tree", {}),
    "dark region: detector (21 pixels)": ("predstereo_dark_detect", {}),
    "dark region: popcount tree": ("predstereo_adder_tree", {"IN_WIDTH": 1}),
    "line checks": ("predstereo_line_decode", {}),
    "line interface (line checks, beat register, flow control)": ("predstereo_line_interface", {}),
    "divider (shared)": ("predstereo_divider", {}),
    "squarer SERIAL": ("predstereo_squarer", {"SQUARER": '"SERIAL"'}),
    "squarer MUL": ("predstereo_squarer", {"SQUARER": '"MUL"'}),
    "brightness weights": ("predstereo_weight", {}),
    "decision tree (one pass)": ("predstereo_tree", {}),
    "predictor (tree, two passes)": ("predstereo_predictor", {}),
    "decision tree, walk (area profile)": ("predstereo_tree_walk", {}),
    "predictor, walk (area profile)": ("predstereo_predictor", {"TREE": '"WALK"'}),
    "frame accumulators, clearing (area profile)": ("predstereo_frame_acc", {"CLEARING": 1}),
    "frame accumulators + snapshot": ("predstereo_frame_acc", {}),
    "register file": ("predstereo_regs", {}),
    "whole block, speed profile": ("predstereo_top", {"PROFILE": '"SPEED"', "SQUARER": '"SERIAL"', "TEXTURE": 0}),
    "whole block, area profile": ("predstereo_top", {"PROFILE": '"AREA"', "SQUARER": '"SERIAL"', "TEXTURE": 0}),
    # SPEC section 8: the texture build, and its new line module.
    "line texture (grey levels, steps, step tree)": ("predstereo_line_texture", {}),
    "whole block, speed profile, texture": ("predstereo_top", {"PROFILE": '"SPEED"', "SQUARER": '"SERIAL"', "TEXTURE": 1}),
    "whole block, area profile, texture": ("predstereo_top", {"PROFILE": '"AREA"', "SQUARER": '"SERIAL"', "TEXTURE": 1}),
    "whole block, squarer MUL": ("predstereo_top", {"SQUARER": '"MUL"'}),
    # The SRAM front end (SPEC 7).
    "SRAM reader, READ_LATENCY 1": ("predstereo_sram_reader", {"READ_LATENCY": 1}),
    "SRAM reader, READ_LATENCY 2": ("predstereo_sram_reader", {"READ_LATENCY": 2}),
    # The ASIC form of the read issue (the area profile's): one skid entry fewer.
    "SRAM reader, READ_LATENCY 1, ISSUE_AHEAD 0": ("predstereo_sram_reader", {"READ_LATENCY": 1, "ISSUE_AHEAD": 0}),
    "SRAM reader, READ_LATENCY 2, ISSUE_AHEAD 0": ("predstereo_sram_reader", {"READ_LATENCY": 2, "ISSUE_AHEAD": 0}),
    "SRAM registers": ("predstereo_sram_regs", {}),
    "whole block with SRAM front end, area profile": ("predstereo_sram_top", {"PROFILE": '"AREA"', "SQUARER": '"SERIAL"'}),
    "whole block with SRAM front end, speed profile": ("predstereo_sram_top", {"PROFILE": '"SPEED"', "SQUARER": '"SERIAL"'}),
}
SLOW_MODULES = {
    "squarer LUT (with the 65536x16 table)": ("predstereo_squarer", {"SQUARER": '"LUT"', "ROM_FILE": ROM}),
    "whole block, squarer LUT": ("predstereo_top", {"SQUARER": '"LUT"', "ROM_FILE": ROM}),
}


def measure(name: str, top: str, params: dict, folder: Path) -> dict:
    tag = "".join(c if c.isalnum() else "_" for c in name)[:40]
    generic = synthesize(top, params, None, folder, f"{tag}_generic")
    osu = synthesize(top, params, "osu018.lib", folder, f"{tag}_osu018")
    sky = synthesize(top, params, "sky130_hd_area.lib", folder, f"{tag}_sky130")
    fmax = sta_fmax(folder / f"{tag}_osu018.v", top, folder / "osu018.lib")
    return {"module": top, "parameters": params, "generic_cells": generic.cells,
            # Yosys appends "+" when some cells (flip-flops) have no CMOS estimate: a lower bound.
            "transistors": int(str(generic.transistors).rstrip("+")) if generic.transistors is not None else None,
            "transistors_lower_bound": str(generic.transistors).endswith("+"),
            "osu018_um2": osu.area_um2, "osu018_cells": osu.cells, "osu018_fmax_mhz": fmax, "sky130_hd_um2": sky.area_um2}


def run(out: Path, include_table: bool = True, modules: dict | None = None, work: Path = SYNTH_DIR / "area") -> dict:
    if not OSU018_LIB.is_file():
        raise InputError(f"{OSU018_LIB}: missing; install it with: sudo apt-get install -y qflow-tech-osu018 opensta")
    folder = prepare(work)
    shutil.copy(OSU018_LIB, folder / "osu018.lib")
    write_liberty(folder / "sky130_hd_area.lib")
    chosen = dict(modules if modules is not None else MODULES)
    if include_table and modules is None:
        chosen.update(SLOW_MODULES)
    results = {}
    for name, (top, params) in chosen.items():
        print(f"synthesising {name} ...", file=sys.stderr, flush=True)
        results[name] = measure(name, top, params, folder)
    out.mkdir(parents=True, exist_ok=True)
    if modules is not None and (out / "area.json").is_file():
        # A partial run updates its rows and keeps the others, in the table's order.
        known = {**MODULES, **SLOW_MODULES}
        previous = {k: v for k, v in json.loads((out / "area.json").read_text()).items() if k in known}
        results = {k: results.get(k, previous.get(k)) for k in known if k in results or k in previous}
    (out / "area.json").write_text(json.dumps(results, indent=2) + "\n")
    lines = ["# Area (Yosys; OSU 0.18 µm with OpenSTA; sky130_fd_sc_hd area-only)", "",
             "| part | module | generic cells | transistors | OSU018 µm² | OSU018 Fmax MHz | sky130 hd µm² |",
             "|---|---|---|---|---|---|---|"]
    for name, r in results.items():
        fmax = f"{r['osu018_fmax_mhz']:.0f}" if r["osu018_fmax_mhz"] else "-"
        lines.append(f"| {name} | {r['module']} | {r['generic_cells']} | {r['transistors']} | {r['osu018_um2']:.0f} | {fmax} | "
                     f"{r['sky130_hd_um2']:.0f} |")
    (out / "area.md").write_text("\n".join(lines) + "\n")
    return results


def main(argv: list[str]) -> int:
    """make area [AREA_ONLY="row;row"]: every row, or only the named ones (merged into the report)."""
    known = {**MODULES, **SLOW_MODULES}
    parser = argparse.ArgumentParser(prog="python -m predstereo.perf.area", description=__doc__.split("\n\n")[0],
                                     epilog=f"rows: {'; '.join(known)}")
    parser.add_argument("--only", metavar="ROW;ROW", help="synthesise only these rows (';'-separated), merged into the report")
    parser.add_argument("--no-table", action="store_true", help="leave out the slow rows (the product-table squarer)")
    args = parser.parse_args(argv)
    try:
        names = only_names(args.only, known, "area rows")
        if names:
            run(REPO_ROOT / "reports", modules={n: known[n] for n in names})
        else:
            run(REPO_ROOT / "reports", include_table=not args.no_table)
    except InputError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
