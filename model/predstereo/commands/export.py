# SPDX-License-Identifier: Apache-2.0
"""`predstereo export`: fitted scikit-learn trees to the hardware's .mem files and manifest."""

from __future__ import annotations

import argparse
from pathlib import Path

from ..errors import InputError
from ..export import export_trees, load_estimator


def register(commands: argparse._SubParsersAction) -> None:
    parser = commands.add_parser("export", help="write a fitted tree pair as sel/conf .mem files and manifest.json")
    parser.add_argument("--selection", type=Path, required=True, metavar="SEL.joblib", help="a fitted DecisionTreeClassifier")
    parser.add_argument("--confidence", type=Path, required=True, metavar="CONF.joblib", help="a fitted DecisionTreeRegressor")
    parser.add_argument("--out", type=Path, required=True, metavar="DIR", help="folder to write")
    parser.add_argument("--description", default="not given", help="what the trees were trained on (goes into the manifest)")
    parser.add_argument("--features", metavar="NAMES", default=None,
                        help="the selection tree's training columns in order, comma-separated, from B_L, K_L, B_R, K_R, T_L, "
                             "T_R; the confidence tree's are those and label (default: the names the trees were fitted "
                             "with, else B_L,K_L,B_R,K_R)")
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    if args.out.exists() and not args.out.is_dir():
        raise InputError(f"{args.out}: exists and is not a folder")
    selection = load_estimator(args.selection, "selection")
    confidence = load_estimator(args.confidence, "confidence")
    names = None if args.features is None else tuple(n.strip() for n in args.features.split(",") if n.strip())
    export_trees(selection, confidence, args.out, args.description, features=names)
    print(f"wrote {', '.join(('sel_nodes.mem', 'sel_leaves.mem', 'conf_nodes.mem', 'conf_leaves.mem', 'manifest.json'))} to {args.out}")
    return 0
