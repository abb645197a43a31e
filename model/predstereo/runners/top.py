# SPDX-License-Identifier: Apache-2.0
"""Running predstereo_top (or predstereo_sram_top) for the command line and the benchmarks: one run on a
beat array, with the parameters of builds.py."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np

from ..builds import FRONTS, SRAM_ADDR_WIDTH, SRAM_READ_LATENCY, SRAM_TOP, TOP, sram_top_parameters, top_parameters
from ..errors import InputError
from ..paths import BUILD_DIR
from ..tb.top_run import FRONT_ENV, INPUT_ENV, OUTPUT_ENV, TREE_ENV
from .cocotb_runner import build_dir_for, locked, run_bench, waves_requested


def simulate(beats: np.ndarray, last: np.ndarray, tree_dir: Path, sim: str, squarer: str, profile: str = "SPEED",
             front: str = "stream", read_latency: int = SRAM_READ_LATENCY, texture: int = 0) -> dict:
    """Run predstereo_top (or, front "sram", predstereo_sram_top with the frame in its SRAM) on these beats
    with the tree files of `tree_dir`, in a TEXTURE = `texture` build; the top_run report."""
    if front not in FRONTS:
        raise InputError(f"unknown front end {front!r}: choose one of {', '.join(FRONTS)}")
    work = BUILD_DIR / "run"
    with locked(work):  # one run at a time uses its input and report files
        work.mkdir(parents=True, exist_ok=True)
        beats_file, report_file = work / "input.npz", work / "report.json"
        np.savez(beats_file, beats=beats, last=last)
        report_file.unlink(missing_ok=True)
        if front == "sram":
            toplevel, params = SRAM_TOP, sram_top_parameters(squarer, profile, read_latency, texture=texture)
            lines_max = (1 << SRAM_ADDR_WIDTH) // 2
            if len(beats) > lines_max:
                raise InputError(f"the frame has {len(beats):,} lines; the SRAM of ADDR_WIDTH {SRAM_ADDR_WIDTH} holds "
                                 f"{lines_max:,} a side")
            extra = {FRONT_ENV: f"{read_latency},{SRAM_ADDR_WIDTH}"}
        else:
            toplevel, params, extra = TOP, top_parameters(squarer, profile, texture), {}
        folder = build_dir_for(toplevel, sim, params, waves_requested())
        try:
            run_bench(toplevel, "predstereo.tb.top_run", Path(__file__).parent.parent / "tb", sim, parameters=params,
                      extra_env={INPUT_ENV: str(beats_file), OUTPUT_ENV: str(report_file),
                                 TREE_ENV: str(Path(tree_dir).resolve()), **extra},
                      quiet=True)
        except (SystemExit, RuntimeError) as error:
            raise InputError(f"the {sim} simulation failed ({error}); see {folder / 'sim.log'}") from None
        if waves_requested():
            print(f"waves: {folder / (toplevel + '.fst' if sim == 'icarus' else 'dump.vcd')}", file=sys.stderr)
        if not report_file.exists():
            raise InputError(f"the {sim} simulation wrote no report; see {folder / 'sim.log'}")
        report = json.loads(report_file.read_text())
        if "refused" in report:
            raise InputError(f"{tree_dir}: not loaded: {report['refused']}; simulate a TEXTURE=1 build (--texture, "
                             "make sim TEXTURE=1) or load a tree of the paper's four features")
        return report
