"""`predstereo sim`: the RTL on a stereo pair in simulation, beside the golden model."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

from ..errors import InputError
from ..features import stream_features
from ..paths import BUILD_DIR, PRODUCT_MEM
from ..sim.datapath_run import INPUT_ENV, OUTPUT_ENV
from ..sim.runner import SIMULATORS, build_dir_for, check_simulator, run_bench, waves_requested
from ..stream import pack_pair
from .pair_args import add_pair_options, read_pair

FIELDS = ("B_L", "K_L", "B_R", "K_R", "N", "proto_error", "overflow")


def register(commands: argparse._SubParsersAction) -> None:
    parser = commands.add_parser("sim", help="run the feature datapath RTL on a pair and compare with the model")
    add_pair_options(parser, required=False)
    parser.add_argument("--sim", choices=SIMULATORS, default="verilator",
                        help="simulator (default: verilator, about 8x faster than icarus on this design)")
    parser.add_argument("--squarer", choices=("LUT", "MUL"), default="LUT", help="squarer build (default: LUT)")
    parser.add_argument("--json", action="store_true", help="print the comparison as JSON")
    parser.set_defaults(run=run)


def simulate(stream_beats: np.ndarray, stream_last: np.ndarray, sim: str, squarer: str) -> dict:
    work = BUILD_DIR / "run"
    work.mkdir(parents=True, exist_ok=True)
    beats_file, report_file = work / "input.npz", work / "report.json"
    np.savez(beats_file, beats=stream_beats, last=stream_last)
    report_file.unlink(missing_ok=True)
    params: dict[str, object] = {"SQUARER": squarer}
    if squarer == "LUT":
        params["ROM_FILE"] = str(PRODUCT_MEM)
    try:
        run_bench(
            "predstereo_datapath",
            "predstereo.sim.datapath_run",
            Path(__file__).parent,
            sim,
            parameters=params,
            extra_env={INPUT_ENV: str(beats_file), OUTPUT_ENV: str(report_file)},
            quiet=True,
        )
    except (SystemExit, RuntimeError) as error:
        raise InputError(f"the {sim} simulation failed ({error}); its log is in {BUILD_DIR / 'sim' / 'predstereo_datapath'}") from None
    if waves_requested():
        folder = build_dir_for("predstereo_datapath", sim, params, True)
        waves = folder / ("predstereo_datapath.fst" if sim == "icarus" else "dump.vcd")
        print(f"waves: {waves}", file=sys.stderr)
    if not report_file.exists():
        raise InputError(f"the {sim} simulation wrote no report; see the sim.log files under {BUILD_DIR / 'sim'}")
    return json.loads(report_file.read_text())


def run(args: argparse.Namespace) -> int:
    check_simulator(args.sim)
    left, right, label = read_pair(args)
    stream = pack_pair(left, right)
    expected = stream_features(stream)[0]
    print(f"simulating {label}: {left.shape[1]}x{left.shape[0]}, {len(stream):,} beats on {args.sim} ...",
          file=sys.stderr, flush=True)
    report = simulate(stream.beats, stream.last, args.sim, args.squarer)
    results = report["results"]
    rtl = results[0] if results else {}
    match = len(results) == 1 and all(rtl.get(f) == getattr(expected, f) for f in FIELDS)
    frame_clocks = report["last_beats"][0] - report["first_beat"] + 1 if report["last_beats"] else None
    latency = rtl["cycle"] - report["last_beats"][0] if rtl and report["last_beats"] else None
    total = rtl["cycle"] - report["first_beat"] + 1 if rtl else None
    summary = {
        "pair": label,
        "simulator": args.sim,
        "rtl": {f: rtl.get(f) for f in FIELDS},
        "model": {f: getattr(expected, f) for f in FIELDS},
        "beats": len(stream),
        "frame_clocks": frame_clocks,
        "latency": latency,
        "cycles": total,
        "results_out": len(results),
        "match": match,
    }
    if args.json:
        print(json.dumps(summary))
    else:
        print(f"{'feature':<12} {'RTL':>10} {'model':>10}")
        for f in FIELDS:
            value_rtl, value_model = summary["rtl"][f], summary["model"][f]
            mark = "" if value_rtl == value_model else "   <-- differs"
            print(f"{f:<12} {value_rtl!s:>10} {value_model!s:>10}{mark}")
        print(f"beats {len(stream)}, clocks for the frame {frame_clocks}, latency after the last beat {latency}, "
              f"first beat to result {total} clocks")
        print("PASS" if match else f"FAIL ({len(results)} results out for 1 frame in)" if len(results) != 1 else "FAIL")
    return 0 if match else 1
