# SPDX-License-Identifier: Apache-2.0
"""Building and running predstereo_top for the command line and the benchmarks: its
parameters for a squarer and a profile, and one run on a beat array."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np

from ..errors import InputError
from ..paths import BUILD_DIR, INIT_DIR, PRODUCT_MEM
from .runner import build_dir_for, locked, run_bench, waves_requested
from .top_run import FRONT_ENV, INPUT_ENV, OUTPUT_ENV, TREE_ENV

TOP = "predstereo_top"
# predstereo_top's PROFILE values (rtl/predstereo_top.v).
PROFILES = ("SPEED", "AREA")
# How frames reach the block: predstereo_top's stream port, or predstereo_sram_top's SRAM reader.
FRONTS = ("stream", "sram")


def top_parameters(squarer: str = "SERIAL", profile: str = "SPEED") -> dict[str, object]:
    """predstereo_top's parameters for a squarer and a profile, with the shipped tree files."""
    if profile not in PROFILES:
        raise InputError(f"unknown profile {profile!r}: choose one of {', '.join(PROFILES)}")
    params: dict[str, object] = {"PROFILE": profile, "SQUARER": squarer}
    if squarer == "LUT":
        params["ROM_FILE"] = str(PRODUCT_MEM)
    for name in ("sel_nodes", "sel_leaves", "conf_nodes", "conf_leaves"):
        params[f"{name.upper()}_FILE"] = str(INIT_DIR / f"{name}.mem")
    return params


SRAM_TOP = "predstereo_sram_top"
# predstereo_sram_top's defaults (rtl/predstereo_sram_top.v).
SRAM_ADDR_WIDTH = 20
SRAM_READ_LATENCY = 1


def reader_issue_ahead(profile: str) -> int:
    """The reader's form in predstereo_sram_top (its ISSUE_AHEAD default): the speed profile's registered
    issue and ring of registers (1), the area profile's issue as logic of tready with a bypass (0)."""
    return 0 if profile == "AREA" else 1


def reader_first_beat(read_latency: int, issue_ahead: int) -> int:
    """Clocks from the reader's start to its first beat (rtl/predstereo_sram_reader.v): the clock after the
    start issues the first read and the SRAM answers READ_LATENCY clocks later, straight onto the output
    in the bypass form (ISSUE_AHEAD 0), into the ring's head register, a clock more, in the other."""
    return read_latency + 1 + issue_ahead


def sram_top_parameters(squarer: str = "SERIAL", profile: str = "SPEED", latency: int = SRAM_READ_LATENCY,
                        addr_width: int = SRAM_ADDR_WIDTH) -> dict[str, object]:
    """predstereo_sram_top's parameters: predstereo_top's, and the SRAM's read latency and address width."""
    if latency not in (1, 2):
        raise InputError(f"READ_LATENCY must be 1 or 2, not {latency}")
    return {**top_parameters(squarer, profile), "READ_LATENCY": latency, "ADDR_WIDTH": addr_width}


def simulate(beats: np.ndarray, last: np.ndarray, tree_dir: Path, sim: str, squarer: str, profile: str = "SPEED",
             front: str = "stream", read_latency: int = SRAM_READ_LATENCY) -> dict:
    """Run predstereo_top (or, front "sram", predstereo_sram_top with the frame in its SRAM) on these beats
    with the tree files of `tree_dir`; the top_run report."""
    if front not in FRONTS:
        raise InputError(f"unknown front end {front!r}: choose one of {', '.join(FRONTS)}")
    work = BUILD_DIR / "run"
    with locked(work):  # one run at a time uses its input and report files
        work.mkdir(parents=True, exist_ok=True)
        beats_file, report_file = work / "input.npz", work / "report.json"
        np.savez(beats_file, beats=beats, last=last)
        report_file.unlink(missing_ok=True)
        if front == "sram":
            toplevel, params = SRAM_TOP, sram_top_parameters(squarer, profile, read_latency)
            lines_max = (1 << SRAM_ADDR_WIDTH) // 2
            if len(beats) > lines_max:
                raise InputError(f"the frame has {len(beats):,} lines; the SRAM of ADDR_WIDTH {SRAM_ADDR_WIDTH} holds "
                                 f"{lines_max:,} a side")
            extra = {FRONT_ENV: f"{read_latency},{SRAM_ADDR_WIDTH}"}
        else:
            toplevel, params, extra = TOP, top_parameters(squarer, profile), {}
        folder = build_dir_for(toplevel, sim, params, waves_requested())
        try:
            run_bench(toplevel, "predstereo.sim.top_run", Path(__file__).parent, sim, parameters=params,
                      extra_env={INPUT_ENV: str(beats_file), OUTPUT_ENV: str(report_file),
                                 TREE_ENV: str(Path(tree_dir).resolve()), **extra},
                      quiet=True)
        except (SystemExit, RuntimeError) as error:
            raise InputError(f"the {sim} simulation failed ({error}); see {folder / 'sim.log'}") from None
        if waves_requested():
            print(f"waves: {folder / (toplevel + '.fst' if sim == 'icarus' else 'dump.vcd')}", file=sys.stderr)
        if not report_file.exists():
            raise InputError(f"the {sim} simulation wrote no report; see {folder / 'sim.log'}")
        return json.loads(report_file.read_text())
