# SPDX-License-Identifier: Apache-2.0
"""The `predstereo` command line. Bad input ends in one line on stderr and exit status 2."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

from . import __version__
from .commands import dataset as dataset_cmd
from .commands import evaluate as evaluate_cmd
from .commands import export as export_cmd
from .commands import features as features_cmd
from .commands import predict as predict_cmd
from .commands import run as run_cmd
from .commands import sim as sim_cmd
from .commands import train as train_cmd
from .errors import InputError


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="predstereo", description="PredStereo hardware predictor tools")
    parser.add_argument("--version", action="version", version=f"predstereo {__version__}")
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for module in (features_cmd, predict_cmd, export_cmd, sim_cmd, dataset_cmd, train_cmd, evaluate_cmd, run_cmd):
        module.register(commands)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return int(args.run(args))
    except InputError as error:
        print(f"predstereo {args.command}: error: {error}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"predstereo {args.command}: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
