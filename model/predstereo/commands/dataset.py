# SPDX-License-Identifier: Apache-2.0
"""`predstereo dataset build`: the labelled table of frames, errors and features."""

from __future__ import annotations

import argparse
from pathlib import Path

from ..paths import CACHE_ENV, disparity_cache_dir


def register(commands: argparse._SubParsersAction) -> None:
    parser = commands.add_parser("dataset", help="build the labelled stereo dataset")
    actions = parser.add_subparsers(dest="action", required=True, metavar="ACTION")
    build = actions.add_parser("build", help="augment pairs, run both algorithms, score them, write a CSV")
    build.add_argument("--source", default="default",
                       help="default (every shipped scene: 69 in 38 families), kitti:DIR or middlebury:DIR "
                            "(default: default)")
    build.add_argument("--algo-a", default="psmnet", help="psmnet or dir:PATH of precomputed maps (default: psmnet)")
    build.add_argument("--algo-b", default="sgbm", help="sgbm or dir:PATH of precomputed maps (default: sgbm)")
    build.add_argument("--out", type=Path, required=True, metavar="FILE.csv")
    build.add_argument("--seeds", type=int, default=None,
                       help="seeds per augmentation group and base pair (default: 3 for default, 1 otherwise)")
    build.add_argument("--limit", type=int, default=None, help="only the first N samples")
    build.add_argument("--cache", type=Path, default=None,
                       help=f"disparity cache folder (default: ${CACHE_ENV}, else {disparity_cache_dir()})")
    build.add_argument("--no-progress", action="store_true", help="no progress bar")
    build.set_defaults(run=run)
    summary = actions.add_parser("summary", help="per-group and per-scene errors and wins of a labelled table, as Markdown")
    summary.add_argument("table", type=Path, metavar="FILE.csv")
    summary.set_defaults(run=run_summary)


def run_summary(args: argparse.Namespace) -> int:
    from ..dataset.build import read_csv
    from ..dataset.summary import format_summary, summary_by
    from ..errors import InputError

    if not args.table.is_file():
        raise InputError(f"{args.table}: no such file")
    try:
        rows = read_csv(args.table)
        print(format_summary(summary_by(rows, "group"), "group"))
        if "scene" in rows[0]:
            print()
            print(format_summary(summary_by(rows, "scene"), "scene"))
    except (KeyError, ValueError) as error:
        raise InputError(f"{args.table}: not a PredStereo dataset table ({error})") from None
    return 0


def run(args: argparse.Namespace) -> int:
    from ..dataset.algorithms import make_algorithm
    from ..dataset.build import build_table, plan_samples
    from ..dataset.sources import DEFAULT_SEEDS, bases_for

    algo_a, algo_b = make_algorithm(args.algo_a, "a"), make_algorithm(args.algo_b, "b")
    bases, _ = bases_for(args.source)
    seeds = args.seeds if args.seeds is not None else DEFAULT_SEEDS.get(args.source, 1)
    plans = plan_samples(bases, seeds)[: args.limit]
    cache = args.cache or disparity_cache_dir()
    print(f"disparity cache: {cache}")
    build_table(plans, algo_a, algo_b, args.out, cache, progress=not args.no_progress)
    return 0
