# SPDX-License-Identifier: Apache-2.0
"""`predstereo train`: the selection and confidence trees from a labelled table."""

from __future__ import annotations

import argparse
from pathlib import Path

from ..paths import REPO_ROOT

DEFAULT_TABLE = REPO_ROOT / "data" / "default.csv"


def register(commands: argparse._SubParsersAction) -> None:
    parser = commands.add_parser("train", help="fit the tree pair (hyper-parameters by leave-one-family-out CV) and export it")
    parser.add_argument("--table", type=Path, default=DEFAULT_TABLE, help="labelled table (default: data/default.csv)")
    parser.add_argument("--out", type=Path, required=True, metavar="DIR",
                        help="tree folder to write; rtl/init replaces the shipped trees (make train does that)")
    parser.add_argument("--scenes", choices=("all", "free"), default="all",
                        help="all: every scene of the table; free: only the scenes whose licence has no non-commercial or "
                             "share-alike terms (the Middlebury ones and the motorcycle pair) (default: all)")
    parser.add_argument("--features", choices=("paper", "texture"), default="paper",
                        help="paper: B_L, K_L, B_R, K_R, for every build; texture: those and T_L, T_R, for a TEXTURE=1 build "
                             "(needs a table with the T columns) (default: paper)")
    parser.add_argument("--confidence", choices=("mae", "low_conf"), default="mae",
                        help="what the confidence tree is fitted for: mae, the lowest mean absolute error (the paper's, and "
                             "the shipped trees'); low_conf, a low_conf flag with the best worse-of-precision-and-recall at "
                             "CONF_MIN 50 (default: mae)")
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from ..training.train import train

    manifest = train(args.table, args.out, scenes=args.scenes, features=args.features, confidence=args.confidence)
    hp = manifest["hyper_parameters"]
    if args.confidence == "mae":
        score = f"held-out MAE {hp['confidence_cv_mae']:.2f}"
    else:
        score = f"held-out low_conf precision and recall both >= {100 * (1 - hp['confidence_cv_mae']):.1f} %"
    print(f"selection tree {hp['selection']} (held-out mean error {hp['selection_cv_error']:.2f} %), "
          f"confidence tree {hp['confidence']} ({score}); wrote {args.out}")
    return 0
