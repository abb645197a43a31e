# SPDX-License-Identifier: Apache-2.0
"""`predstereo predict`: the golden model's choice of algorithm and confidence for a pair."""

from __future__ import annotations

import argparse
import json

from ..features import pair_features
from ..predictor import DEFAULT_CONF_MIN, predict
from .pair_args import add_pair_options, read_pair
from .tree_args import add_tree_option, read_tree


def register(commands: argparse._SubParsersAction) -> None:
    parser = commands.add_parser("predict", help="features, chosen algorithm and confidence of a pair (golden model)")
    add_pair_options(parser, required=True)
    add_tree_option(parser)
    parser.add_argument("--conf-min", type=int, default=DEFAULT_CONF_MIN, choices=range(256), metavar="0..255",
                        help=f"low_conf when confidence < this (CONF_MIN; default {DEFAULT_CONF_MIN})")
    parser.add_argument("--json", action="store_true", help="print the result as JSON")
    parser.add_argument("--texture", action="store_true", help="also print T_L and T_R (the trees read them whatever this says)")
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    left, right, _ = read_pair(args)
    pair, names = read_tree(args)
    feats = pair_features(left, right)
    # T always goes in: a tree that tests T_L or T_R is scored as a TEXTURE = 1 build runs it.
    got = predict(pair, feats.vector(), args.conf_min, texture=feats.texture())
    label, confidence, low = int(got.label[0]), int(got.confidence[0]), bool(got.low_conf[0])
    shown = dict(zip(("B_L", "K_L", "B_R", "K_R"), feats.vector(), strict=True))
    if args.texture:
        shown.update({"T_L": feats.T_L, "T_R": feats.T_R})
    result = {
        "features": shown,
        "N": feats.N,
        "label": label,
        "algorithm": names[label],
        "confidence": confidence,
        "low_conf": low,
    }
    if args.json:
        print(json.dumps(result))
        return 0
    print("features  " + "  ".join(f"{k}={v}" for k, v in result["features"].items()) + f"  N={feats.N}")
    print(f"choice    {names[label]} (label {label})")
    print(f"confidence {confidence}{'  LOW: hand over to the higher-level system' if low else ''}")
    return 0
