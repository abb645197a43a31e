# SPDX-License-Identifier: Apache-2.0
"""Gate-level simulation: predstereo_top synthesized by Yosys to a flat generic
netlist, then run through the same top-level regression as the RTL.

    python -m predstereo.runners.gls [--sim icarus|verilator] [--test NAME ...]

The netlist is Yosys's own gate library (`synth -flatten`) written as plain
Verilog: the tree reset images and every constant folded in, no behavioural
model left. What it catches that the RTL runs cannot: a synthesis/simulation
mismatch (a sensitivity list, a blocking assignment, a `casez` read two
ways), an X that escapes reset (Icarus keeps every flop X until reset
writes it), and a reliance on initial values (Verilator starts every flop at
a random value). It is rebuilt only when rtl/ changes.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import sys
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from ..errors import InputError
from ..paths import BUILD_DIR, REPO_ROOT, RTL_DIR
from ..perf.synth import READ_RTL, prepare, yosys
from ..tb.common import PARAMS_ENV, SUMMARY_ENV
from .cocotb_runner import SIMULATORS

TOP = "predstereo_top"
GLS_DIR = BUILD_DIR / "gls"
TOP_BENCH = REPO_ROOT / "tb" / "top" / "test_top.py"
UNOPTIMISED = "OPT_FAST=-O0 OPT_SLOW=-O0 OPT_GLOBAL=-O0"


@dataclass(frozen=True)
class Netlist:
    path: Path
    cells: int
    flops: int


def rtl_digest() -> str:
    """Every file the synthesis reads: the RTL and the reset images."""
    digest = hashlib.sha1()
    for path in sorted([*RTL_DIR.glob("*.v"), *(RTL_DIR / "include").glob("*.vh"), *(RTL_DIR / "init").glob("*.mem")]):
        digest.update(path.name.encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()[:12]


def gate_netlist(texture: int = 0) -> Netlist:
    """predstereo_top at its default parameters (the SERIAL squarer, the shipped trees), with TEXTURE =
    `texture`, as a flat generic netlist; built once per RTL version."""
    folder = GLS_DIR / (rtl_digest() + ("-texture" if texture else ""))
    netlist, stat_file = folder / f"{TOP}_gl.v", folder / "stat.json"
    if not netlist.exists() or not stat_file.exists():
        prepare(folder)
        sources = " ".join(f"rtl/{p.name}" for p in sorted((folder / "rtl").glob("*.v")))
        script = [
            f"{READ_RTL} {sources}",
            *([f"chparam -set TEXTURE {texture} {TOP}"] if texture else []),
            f"hierarchy -check -top {TOP}",
            f"synth -flatten -top {TOP}",
            "opt_clean -purge",
            "check -assert",
            "tee -q -o stat.json stat -json",
            f"write_verilog -noattr {netlist.name}",
        ]
        yosys("\n".join(script) + "\n", folder, "gls")
    stat = json.loads(stat_file.read_text())
    design = stat.get("design", next(iter(stat["modules"].values())))
    by_type = design.get("num_cells_by_type", {})
    flops = sum(int(n) for kind, n in by_type.items() if "DFF" in kind)
    return Netlist(netlist, int(design.get("num_cells", 0)), flops)


def run_gate_level(sim: str, testcase: Sequence[str] | None = None, summary: Path | None = None,
                   texture: int = 0) -> tuple[int, int]:
    """The top-level regression (tb/top) on the netlist of a TEXTURE = `texture` build: (tests run, tests
    failed). Under pytest a failed test fails the caller, as the RTL run does."""
    from cocotb_tools.check_results import get_results

    from .cocotb_runner import run_bench

    if sim not in SIMULATORS:
        raise InputError(f"unknown simulator {sim!r}; choose one of {', '.join(SIMULATORS)}")
    netlist = gate_netlist(texture)
    if str(TOP_BENCH.parent) not in sys.path:  # the bench's own helpers (top_env) beside it
        sys.path.insert(0, str(TOP_BENCH.parent))
    env = {SUMMARY_ENV: str(summary)} if summary is not None else {}
    if texture:
        env[PARAMS_ENV] = json.dumps({"TEXTURE": texture})  # the bench's side: six features, 640 clocks
    # The netlist is 35,000 one-line gates: g++ at -Os takes minutes on it, at -O0 a
    # fraction, and the simulation itself takes seconds either way.
    flags = os.environ.get("MAKEFLAGS", "")
    os.environ["MAKEFLAGS"] = f"{flags}{'' if ' -- ' in f' {flags} ' else ' --'} {UNOPTIMISED}".strip()
    try:
        results = run_bench(TOP, TOP_BENCH.stem, TOP_BENCH.parent, sim, sources=[netlist.path], testcase=testcase,
                            extra_env=env, quiet=True, random_init=True)
    finally:
        os.environ["MAKEFLAGS"] = flags
    return get_results(results)


REPORT = REPO_ROOT / "reports" / "gls.json"


def write_report(netlist: Netlist, runs: dict[str, dict]) -> None:
    """reports/gls.json: the netlist's size and each simulator's run of the top regression on it."""
    data = {"netlist": {"cells": netlist.cells, "flops": netlist.flops}, "simulators": runs}
    REPORT.write_text(json.dumps(data, indent=2) + "\n")


def read_summary(path: Path) -> list[dict]:
    return [json.loads(line) for line in path.read_text().splitlines() if line.strip()] if path.exists() else []


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m predstereo.runners.gls", description=__doc__.split("\n\n")[0])
    parser.add_argument("--sim", choices=SIMULATORS, action="append", help="simulator (default: both)")
    parser.add_argument("--test", action="append", help="one test class of tb/top (default: all)")
    args = parser.parse_args(argv)
    try:
        started = time.monotonic()
        netlist = gate_netlist()
        print(
            f"netlist {netlist.path.relative_to(REPO_ROOT)}: {netlist.cells} cells, {netlist.flops} flip-flops "
            f"({time.monotonic() - started:.0f} s)"
        )
        rows, failed = [], False
        runs: dict[str, dict] = {}
        for sim in args.sim or list(SIMULATORS):
            summary = GLS_DIR / f"summary-{sim}.jsonl"
            summary.unlink(missing_ok=True)
            started = time.monotonic()
            tests, failures = run_gate_level(sim, args.test, summary)
            failed |= failures > 0 or tests == 0  # tests counts skipped ones too (the slow OverflowTest)
            entries = read_summary(summary)
            run = runs[sim] = {
                "tests": len(entries), "failed": failures, "frames": sum(e["frames"] for e in entries),
                "clocks": sum(e["clocks"] for e in entries), "max_latency": max((e["max_latency"] for e in entries), default=None),
                "seconds": round(time.monotonic() - started), "passed": failures == 0 and tests > 0}
            rows += [(sim, e["test"], e["frames"], e["clocks"], f"worst latency {e['max_latency']}") for e in entries]
            rows.append((sim, f"all {len(entries)} run", run["frames"], run["clocks"],
                         f"{'PASS' if run['passed'] else 'FAIL'}: {failures} failed, {run['seconds']} s"))
    except InputError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    print(f"\n{'simulator':10} {'test':22} {'frames':>7} {'clocks':>9}  result")
    for sim, test, frames, clocks, status in rows:
        print(f"{sim:10} {test:22} {frames:7d} {clocks:9d}  {status}".rstrip())
    print("\ngate-level regression", "FAILED" if failed else "PASSED")
    if args.sim is None and args.test is None:  # only the whole regression on both simulators is the report
        write_report(netlist, runs)
        print(f"wrote {REPORT.relative_to(REPO_ROOT)}")
    return 1 if failed else 0


if __name__ == "__main__":
    os.environ.setdefault("PYTHONUNBUFFERED", "1")
    raise SystemExit(main())
