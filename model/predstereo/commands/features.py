# SPDX-License-Identifier: Apache-2.0
"""`predstereo features`: the four integer features of a pair, beside the paper's float ones (and, with
--texture, the texture T of SPEC section 8)."""

from __future__ import annotations

import argparse
import json

from ..constants import TEXTURE_FRACTION_BITS
from ..features import pair_features
from ..reference import brightness_of, dark_percent_of, float_features
from .pair_args import add_pair_options, read_pair


def register(commands: argparse._SubParsersAction) -> None:
    parser = commands.add_parser("features", help="compute B_L, K_L, B_R, K_R and N of a stereo pair")
    add_pair_options(parser, required=True)
    parser.add_argument("--json", action="store_true", help="print B_L, K_L, B_R, K_R and N as JSON")
    parser.add_argument("--texture", action="store_true", help="also print T_L and T_R (SPEC section 8, a TEXTURE=1 build)")
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    left, right, _ = read_pair(args)
    feats = pair_features(left, right)
    if args.json:
        result = {"B_L": feats.B_L, "K_L": feats.K_L, "B_R": feats.B_R, "K_R": feats.K_R, "N": feats.N}
        if args.texture:
            result.update({"T_L": feats.T_L, "T_R": feats.T_R})
        print(json.dumps(result))
        return 0
    print(f"{'image':<6} {'B':>8} {'brightness':>10} {'(float)':>8}   {'K':>7} {'dark %':>7} {'(float)':>8}")
    for name, b, k, image in (("left", feats.B_L, feats.K_L, left), ("right", feats.B_R, feats.K_R, right)):
        ref = float_features(image)
        print(
            f"{name:<6} {b:>8} {brightness_of(b):>10.3f} {ref.brightness:>8.3f}   "
            f"{k:>7} {dark_percent_of(k):>7.3f} {ref.dark_percent:>8.3f}"
        )
    print(f"N = {feats.N} pixels ({left.shape[1]}x{left.shape[0]})")
    if args.texture:
        scale = 1 << TEXTURE_FRACTION_BITS
        print(f"T_L = {feats.T_L} (mean grey step {feats.T_L / scale:.3f}), T_R = {feats.T_R} ({feats.T_R / scale:.3f})")
    return 0
