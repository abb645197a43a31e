"""`predstereo train`: the selection and confidence trees from a labelled table."""

from __future__ import annotations

import argparse
from pathlib import Path

from ..paths import INIT_DIR, REPO_ROOT

DEFAULT_TABLE = REPO_ROOT / "data" / "default.csv"


def register(commands: argparse._SubParsersAction) -> None:
    parser = commands.add_parser("train", help="fit the tree pair (LOGO-CV hyper-parameters) and export it")
    parser.add_argument("--table", type=Path, default=DEFAULT_TABLE, help="labelled table (default: data/default.csv)")
    parser.add_argument("--out", type=Path, default=INIT_DIR, help="tree folder to write (default: rtl/init)")
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from ..training.train import train

    manifest = train(args.table, args.out)
    hp = manifest["hyper_parameters"]
    print(f"selection tree {hp['selection']} (LOGO accuracy {100 * hp['selection_cv_accuracy']:.1f} %), "
          f"confidence tree {hp['confidence']} (LOGO MAE {hp['confidence_cv_mae']:.2f}); wrote {args.out}")
    return 0
