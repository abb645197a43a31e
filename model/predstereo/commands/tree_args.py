# SPDX-License-Identifier: Apache-2.0
"""The --tree option: a folder of the four .mem files (default: the shipped rtl/init)."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from ..paths import INIT_DIR
from ..predictor import ALGORITHMS
from ..treefiles import MANIFEST, TreePair, read_tree_files


def add_tree_option(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--tree", metavar="DIR", type=Path, default=None,
                        help="folder with sel_nodes.mem, sel_leaves.mem, conf_nodes.mem, conf_leaves.mem (default: rtl/init)")


def read_tree(args: argparse.Namespace) -> tuple[TreePair, tuple[str, str]]:
    """The tree pair and the names of the two algorithms (from the manifest when there is one)."""
    if args.tree is None:
        args.tree = INIT_DIR
    pair = read_tree_files(args.tree)
    names = ALGORITHMS
    manifest = Path(args.tree) / MANIFEST
    if manifest.is_file():
        try:
            classes = json.loads(manifest.read_text()).get("classes", {})
            names = (str(classes.get("0", names[0])), str(classes.get("1", names[1])))
        except (json.JSONDecodeError, AttributeError):
            pass
    return pair, names
