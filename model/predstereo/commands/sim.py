"""`predstereo sim`: predstereo_top on a stereo pair in simulation, beside the golden model."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

from .. import regmap
from ..errors import InputError
from ..features import stream_features
from ..paths import BUILD_DIR, INIT_DIR, PRODUCT_MEM
from ..predictor import DEFAULT_CONF_MIN, predict
from ..sim.runner import SIMULATORS, build_dir_for, check_simulator, locked, run_bench, waves_requested
from ..sim.top_run import INPUT_ENV, OUTPUT_ENV, TREE_ENV
from ..stream import pack_pair
from .pair_args import add_pair_options, read_pair
from .tree_args import add_tree_option, read_tree

TOP = "predstereo_top"


def register(commands: argparse._SubParsersAction) -> None:
    parser = commands.add_parser("sim", help="run predstereo_top on a pair in simulation and compare with the golden model")
    add_pair_options(parser, required=False)
    add_tree_option(parser)
    parser.add_argument("--sim", choices=SIMULATORS, default="verilator",
                        help="simulator (default: verilator, about 8x faster than icarus on this design)")
    parser.add_argument("--squarer", choices=("SERIAL", "MUL", "LUT"), default="SERIAL",
                        help="squarer build (default: SERIAL, the smallest and the only one at 200 MHz on an ECP5; "
                             "see docs/PERFORMANCE.md)")
    parser.add_argument("--json", action="store_true", help="print the comparison as JSON")
    parser.set_defaults(run=run)


def top_parameters(squarer: str) -> dict[str, object]:
    params: dict[str, object] = {"SQUARER": squarer}
    if squarer == "LUT":
        params["ROM_FILE"] = str(PRODUCT_MEM)
    for name in ("sel_nodes", "sel_leaves", "conf_nodes", "conf_leaves"):
        params[f"{name.upper()}_FILE"] = str(INIT_DIR / f"{name}.mem")
    return params


def simulate(beats: np.ndarray, last: np.ndarray, tree_dir: Path, sim: str, squarer: str) -> dict:
    work = BUILD_DIR / "run"
    with locked(work):  # one run at a time uses its input and report files
        work.mkdir(parents=True, exist_ok=True)
        beats_file, report_file = work / "input.npz", work / "report.json"
        np.savez(beats_file, beats=beats, last=last)
        report_file.unlink(missing_ok=True)
        params = top_parameters(squarer)
        folder = build_dir_for(TOP, sim, params, waves_requested())
        try:
            run_bench(TOP, "predstereo.sim.top_run", Path(__file__).parent, sim, parameters=params,
                      extra_env={INPUT_ENV: str(beats_file), OUTPUT_ENV: str(report_file), TREE_ENV: str(Path(tree_dir).resolve())},
                      quiet=True)
        except (SystemExit, RuntimeError) as error:
            raise InputError(f"the {sim} simulation failed ({error}); see {folder / 'sim.log'}") from None
        if waves_requested():
            print(f"waves: {folder / (TOP + '.fst' if sim == 'icarus' else 'dump.vcd')}", file=sys.stderr)
        if not report_file.exists():
            raise InputError(f"the {sim} simulation wrote no report; see {folder / 'sim.log'}")
        return json.loads(report_file.read_text())


def run(args: argparse.Namespace) -> int:
    check_simulator(args.sim)
    left, right, label_text = read_pair(args)
    pair, names = read_tree(args)
    stream = pack_pair(left, right)
    feats = stream_features(stream)[0]
    model = predict(pair, feats.vector(), DEFAULT_CONF_MIN)
    expected = {"features": list(feats.vector()), "N": feats.N, "label": int(model.label[0]),
                "confidence": int(model.confidence[0]), "low_conf": bool(model.low_conf[0]), "error": False}
    print(f"simulating {label_text}: {left.shape[1]}x{left.shape[0]}, {len(stream):,} beats on {args.sim} "
          f"with the tree in {args.tree} ...", file=sys.stderr, flush=True)
    report = simulate(stream.beats, stream.last, args.tree, args.sim, args.squarer)
    results = report["results"]
    out = results[0] if results else {}
    regs = report["registers"]
    rtl = {"features": regs["FEATURES"], "N": regs["PIXELS"], "label": out.get("label"), "confidence": out.get("confidence"),
           "low_conf": out.get("low_conf"), "error": out.get("error")}
    from_result_register = regmap.decode_result(regs["RESULT"])
    registers_agree = all(from_result_register[k] == rtl[k] for k in ("label", "confidence", "low_conf", "error"))
    match = len(results) == 1 and rtl == expected and registers_agree and regs["FRAME_COUNT"] == 1
    cycles = out["cycle"] - report["first_beat"] + 1 if out else None
    latency = out["cycle"] - report["last_beat"] if out else None
    summary = {**{k: rtl[k] for k in ("features", "label", "confidence", "low_conf")},
               "algorithm": names[rtl["label"]] if rtl["label"] in (0, 1) else None,
               "N": rtl["N"], "error": rtl["error"], "model": expected, "beats": len(stream), "cycles": cycles,
               "latency": latency, "results_out": len(results), "apb_transfers": report["apb_transfers"],
               "simulator": args.sim, "match": match}
    if args.json:
        print(json.dumps(summary))
        return 0 if match else 1
    print(f"{'':<12} {'RTL':>10} {'model':>10}")
    rows = [(name, rtl["features"][i], expected["features"][i]) for i, name in enumerate(("B_L", "K_L", "B_R", "K_R"))]
    rows += [(k, rtl[k], expected[k]) for k in ("N", "label", "confidence", "low_conf", "error")]
    for name, got, want in rows:
        print(f"{name:<12} {got!s:>10} {want!s:>10}{'' if got == want else '   <-- differs'}")
    print(f"choice: {names[expected['label']]}; tree loaded by {report['apb_transfers'] - 8} APB writes")
    print(f"beats {len(stream)}, first beat to result {cycles} clocks, latency after the last beat {latency} clocks")
    print("PASS" if match else f"FAIL ({len(results)} results for 1 frame)" if len(results) != 1 else "FAIL")
    return 0 if match else 1
