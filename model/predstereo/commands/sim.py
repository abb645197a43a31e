# SPDX-License-Identifier: Apache-2.0
"""`predstereo sim`: predstereo_top (or predstereo_sram_top) on a stereo pair in simulation, beside the golden model."""

from __future__ import annotations

import argparse
import json
import sys

from .. import regmap
from ..builds import FRONTS, PROFILES, SIMULATORS, SRAM_READ_LATENCY
from ..features import stream_features
from ..paths import TEXTURE_INIT_DIR
from ..predictor import DEFAULT_CONF_MIN, predict
from ..stream import pack_pair
from .pair_args import add_pair_options, read_pair
from .tree_args import add_tree_option, read_tree


def register(commands: argparse._SubParsersAction) -> None:
    parser = commands.add_parser("sim", help="run predstereo_top on a pair in simulation and compare with the golden model")
    add_pair_options(parser, required=False)
    add_tree_option(parser)
    parser.add_argument("--sim", choices=SIMULATORS, default="verilator",
                        help="simulator (default: verilator, about 8x faster than icarus on this design)")
    parser.add_argument("--squarer", choices=("SERIAL", "MUL", "LUT"), default="SERIAL",
                        help="squarer build (default: SERIAL, the smallest and the only one at 200 MHz on an ECP5; "
                             "see docs/PERFORMANCE.md)")
    parser.add_argument("--profile", choices=PROFILES, default="SPEED",
                        help="RTL build profile (default: SPEED, the FPGA build; AREA is the ASIC build, see docs/ARCHITECTURE.md)")
    parser.add_argument("--front", choices=FRONTS, default="stream",
                        help="how the frame reaches the block: stream (predstereo_top's AXI4-Stream port, the default) or "
                             "sram (predstereo_sram_top, the frame written into a dual-port SRAM model and read by its reader)")
    parser.add_argument("--read-latency", type=int, choices=(1, 2), default=SRAM_READ_LATENCY,
                        help=f"with --front sram: the SRAM's read latency in clocks (default {SRAM_READ_LATENCY})")
    parser.add_argument("--texture", action="store_true",
                        help="a TEXTURE=1 build (SPEC section 8: T_L, T_R as tree slots 5, 6), with the six-feature trees "
                             f"of {TEXTURE_INIT_DIR.relative_to(TEXTURE_INIT_DIR.parents[2])} unless --tree says otherwise")
    parser.add_argument("--json", action="store_true", help="print the comparison as JSON")
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    # cocotb and the simulators load only when a simulation runs: the rest of the command line works without them.
    from ..runners.cocotb_runner import check_simulator
    from ..runners.top import simulate

    check_simulator(args.sim)
    if args.texture and args.tree is None:
        args.tree = TEXTURE_INIT_DIR
    left, right, label_text = read_pair(args)
    pair, names = read_tree(args)
    stream = pack_pair(left, right)
    feats = stream_features(stream)[0]
    # A TEXTURE = 0 build's slots 5 and 6 read 0 (predict's default), a TEXTURE = 1 build's the frame's T.
    model = predict(pair, feats.vector(), DEFAULT_CONF_MIN, texture=feats.texture() if args.texture else None)
    expected = {"features": list(feats.vector()), "N": feats.N, "label": int(model.label[0]),
                "confidence": int(model.confidence[0]), "low_conf": bool(model.low_conf[0]), "error": False}
    if args.texture:
        expected["texture"] = list(feats.texture())
    front = "stream" if args.front == "stream" else f"SRAM front end, read latency {args.read_latency}"
    print(f"simulating {label_text}: {left.shape[1]}x{left.shape[0]}, {len(stream):,} beats on {args.sim} "
          f"({args.profile} profile, {front}, TEXTURE={int(args.texture)}) "
          f"with the tree in {args.tree} ...", file=sys.stderr, flush=True)
    report = simulate(stream.beats, stream.last, args.tree, args.sim, args.squarer, args.profile, args.front, args.read_latency,
                      int(args.texture))
    results = report["results"]
    out = results[0] if results else {}
    regs = report["registers"]
    rtl = {"features": regs["FEATURES"], "N": regs["PIXELS"], "label": out.get("label"), "confidence": out.get("confidence"),
           "low_conf": out.get("low_conf"), "error": out.get("error")}
    if args.texture:
        rtl["texture"] = regs["TEXTURE"]
    from_result_register = regmap.decode_result(regs["RESULT"])
    registers_agree = all(from_result_register[k] == rtl[k] for k in ("label", "confidence", "low_conf", "error"))
    match = len(results) == 1 and rtl == expected and registers_agree and regs["FRAME_COUNT"] == 1
    cycles = out["cycle"] - report["first_beat"] + 1 if out else None
    latency = out["cycle"] - report["last_beat"] if out else None
    from_start = out["cycle"] - report["start"] + 1 if out and report.get("start") is not None else None
    summary = {**{k: rtl[k] for k in ("features", "label", "confidence", "low_conf")},
               "algorithm": names[rtl["label"]] if rtl["label"] in (0, 1) else None,
               "N": rtl["N"], "error": rtl["error"], "model": expected, "beats": len(stream), "cycles": cycles,
               "latency": latency, "results_out": len(results), "apb_transfers": report["apb_transfers"],
               "simulator": args.sim, "profile": args.profile, "front": args.front, "start_to_result": from_start,
               "texture": rtl.get("texture"), "caps": regs["CAPS"],
               "match": match}
    if args.json:
        print(json.dumps(summary))
        return 0 if match else 1
    print(f"{'':<12} {'RTL':>10} {'model':>10}")
    rows = [(name, rtl["features"][i], expected["features"][i]) for i, name in enumerate(("B_L", "K_L", "B_R", "K_R"))]
    if args.texture:
        rows += [(name, rtl["texture"][i], expected["texture"][i]) for i, name in enumerate(("T_L", "T_R"))]
    rows += [(k, rtl[k], expected[k]) for k in ("N", "label", "confidence", "low_conf", "error")]
    for name, got, want in rows:
        print(f"{name:<12} {got!s:>10} {want!s:>10}{'' if got == want else '   <-- differs'}")
    print(f"choice: {names[expected['label']]}; tree loaded by {report['tree_writes']} APB writes")
    print(f"beats {len(stream)}, first beat to result {cycles} clocks, latency after the last beat {latency} clocks")
    if from_start is not None:
        print(f"SRAM front end: start to result {from_start} clocks "
              f"(start to first beat {report['first_beat'] - report['start']}, read latency {args.read_latency})")
    print("PASS" if match else f"FAIL ({len(results)} results for 1 frame)" if len(results) != 1 else "FAIL")
    return 0 if match else 1
