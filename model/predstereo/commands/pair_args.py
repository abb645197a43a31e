# SPDX-License-Identifier: Apache-2.0
"""The --left/--right options shared by the commands that read a stereo pair."""

from __future__ import annotations

import argparse

import numpy as np

from ..defaults import DEFAULT_PAIR_NAME, default_pair
from ..errors import InputError
from ..imageio import load_pair


def add_pair_options(parser: argparse.ArgumentParser, required: bool) -> None:
    suffix = "" if required else f" (default: the embedded {DEFAULT_PAIR_NAME} pair)"
    parser.add_argument("--left", metavar="L.png", required=required, help="left view" + suffix)
    parser.add_argument("--right", metavar="R.png", required=required, help="right view" + suffix)


def read_pair(args: argparse.Namespace) -> tuple[np.ndarray, np.ndarray, str]:
    """The pair named on the command line, or the embedded default; with a label for reports."""
    if args.left is None and args.right is None:
        left, right = default_pair()
        return left, right, DEFAULT_PAIR_NAME
    if args.left is None or args.right is None:
        raise InputError("give both --left and --right, or neither for the default pair")
    left, right = load_pair(args.left, args.right)
    return left, right, f"{args.left} + {args.right}"
