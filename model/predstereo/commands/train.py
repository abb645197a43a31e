# SPDX-License-Identifier: Apache-2.0
"""`predstereo train`: the selection and confidence trees from a labelled table."""

from __future__ import annotations

import argparse
from pathlib import Path

from ..paths import REPO_ROOT

DEFAULT_TABLE = REPO_ROOT / "data" / "default.csv"


def register(commands: argparse._SubParsersAction) -> None:
    parser = commands.add_parser("train", help="fit the tree pair (hyper-parameters by leave-one-scene-out CV) and export it")
    parser.add_argument("--table", type=Path, default=DEFAULT_TABLE, help="labelled table (default: data/default.csv)")
    parser.add_argument("--out", type=Path, required=True, metavar="DIR",
                        help="tree folder to write; rtl/init replaces the shipped trees (make train does that)")
    parser.add_argument("--scenes", choices=("all", "free"), default="all",
                        help="all: every scene of the table; free: only the scenes whose licence has no non-commercial or "
                             "share-alike terms (the Middlebury ones and the motorcycle pair) (default: all)")
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from ..training.train import train

    manifest = train(args.table, args.out, scenes=args.scenes)
    hp = manifest["hyper_parameters"]
    print(f"selection tree {hp['selection']} (held-out mean error {hp['selection_cv_error']:.2f} %), "
          f"confidence tree {hp['confidence']} (held-out MAE {hp['confidence_cv_mae']:.2f}); wrote {args.out}")
    return 0
