# SPDX-License-Identifier: Apache-2.0
"""`predstereo evaluate`: the paper's experiments on a labelled table; writes reports/."""

from __future__ import annotations

import argparse
from pathlib import Path

from ..paths import REPO_ROOT


def register(commands: argparse._SubParsersAction) -> None:
    parser = commands.add_parser("evaluate", help="Table 3, Table 6, crucial frames, confidence, safety buffer, feature sets, "
                                                  "learning curve -> reports/")
    parser.add_argument("--table", type=Path, default=REPO_ROOT / "data" / "default.csv")
    parser.add_argument("--out", type=Path, default=REPO_ROOT / "reports")
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from ..training.reports import write_reports

    result = write_reports(args.table, args.out)
    print("Table 3 mean accuracy: " + ", ".join(f"{m} {v['mean']:.1f}" for m, v in result["table3"].items()))
    print("Table 6 mean 3-px error: " + ", ".join(f"{s} {v['mean']:.2f}" for s, v in result["table6"].items()))
    print(f"selection accuracy {result['selection_accuracy']:.1f} %, crucial {result['crucial_accuracy']:.1f} %, "
          f"confidence MAE {result['confidence_mae']:.2f}; wrote {args.out}")
    return 0
