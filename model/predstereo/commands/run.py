# SPDX-License-Identifier: Apache-2.0
"""`predstereo run`: the whole PredStereo loop on a pair: features, prediction, only the chosen algorithm."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import cv2
import numpy as np

from ..errors import InputError
from ..features import pair_features
from ..predictor import DEFAULT_CONF_MIN, predict
from .pair_args import add_pair_options, read_pair
from .tree_args import add_tree_option, read_tree


def register(commands: argparse._SubParsersAction) -> None:
    parser = commands.add_parser("run", help="predict, run only the chosen algorithm, write its disparity map")
    add_pair_options(parser, required=True)
    add_tree_option(parser)
    parser.add_argument("--out", type=Path, default=Path("disparity.png"),
                        help="16-bit KITTI PNG to write (default: disparity.png); a colour preview goes beside it")
    parser.add_argument("--gt", type=Path, default=None, help="ground truth (KITTI PNG, .pfm or .npy): score both algorithms")
    parser.add_argument("--conf-min", type=int, default=DEFAULT_CONF_MIN, choices=range(256), metavar="0..255")
    parser.add_argument("--json", action="store_true")
    parser.set_defaults(run=run)


def preview(disparity: np.ndarray, path: Path) -> None:
    valid = np.isfinite(disparity) & (disparity > 0)
    top = float(np.percentile(disparity[valid], 99)) if valid.any() else 1.0
    scaled = np.clip(np.where(valid, disparity, 0) / max(top, 1e-6) * 255, 0, 255).astype(np.uint8)
    colour = cv2.applyColorMap(scaled, cv2.COLORMAP_TURBO)
    colour[~valid] = 0
    cv2.imwrite(str(path), colour)


def run(args: argparse.Namespace) -> int:
    from ..dataset.algorithms import Psmnet, Sgbm
    from ..dataset.disparity_io import read_disparity, write_kitti_png
    from ..dataset.metrics import three_pixel_error

    left, right, _ = read_pair(args)
    trees, names = read_tree(args)
    if args.out.suffix.lower() != ".png":
        raise InputError(f"--out {args.out}: the disparity map is written as a 16-bit PNG; give a .png name")
    truth = read_disparity(args.gt) if args.gt else None
    if truth is not None and truth.shape != left.shape[:2]:
        raise InputError(f"{args.gt}: ground truth {truth.shape[1]}x{truth.shape[0]}, but the images are {left.shape[1]}x{left.shape[0]}")
    feats = pair_features(left, right)
    got = predict(trees, feats.vector(), args.conf_min, texture=feats.texture())
    label, confidence, low = int(got.label[0]), int(got.confidence[0]), bool(got.low_conf[0])
    algorithms = (Psmnet(), Sgbm())
    disparity = algorithms[label].compute(left, right)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    write_kitti_png(args.out, disparity)
    preview_path = args.out.with_name(args.out.stem + "_preview.png")
    preview(disparity, preview_path)
    result: dict = {"features": dict(zip(("B_L", "K_L", "B_R", "K_R"), feats.vector(), strict=True)), "label": label,
                    "algorithm": names[label], "confidence": confidence, "low_conf": low, "disparity": str(args.out),
                    "preview": str(preview_path)}
    if truth is not None:
        other = algorithms[1 - label].compute(left, right)
        errors = {label: three_pixel_error(disparity, truth).error, 1 - label: three_pixel_error(other, truth).error}
        result.update({"err_a": round(errors[0], 3), "err_b": round(errors[1], 3),
                       "choice_right": bool(errors[label] <= errors[1 - label])})
    if args.json:
        print(json.dumps(result))
        return 0
    print(f"choice     {names[label]} (label {label}), confidence {confidence}"
          f"{'  LOW: hand over to the higher-level system' if low else ''}")
    print(f"disparity  {args.out} (KITTI 16-bit), preview {preview_path}")
    if truth is not None:
        verdict = "right" if result["choice_right"] else "wrong"
        print(f"3-px error A {result['err_a']:.2f} %, B {result['err_b']:.2f} %: the choice was {verdict}")
    return 0
