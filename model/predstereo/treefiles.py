# SPDX-License-Identifier: Apache-2.0
"""The four `$readmemh` tree files and their manifest (SPEC section 4)."""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .errors import InputError
from .tree import LEAF_SLOTS, NODE_SLOTS, THRESHOLD_WIDTH, CompleteTree

FILES = ("sel_nodes.mem", "sel_leaves.mem", "conf_nodes.mem", "conf_leaves.mem")
MANIFEST = "manifest.json"


@dataclass(frozen=True)
class TreePair:
    selection: CompleteTree
    confidence: CompleteTree


def node_word(feature: int, threshold: int) -> int:
    """The register word {9'b0, feature[2:0], threshold[19:0]}."""
    return (int(feature) << THRESHOLD_WIDTH) | int(threshold)


def node_words(tree: CompleteTree) -> list[int]:
    return [node_word(f, t) for f, t in zip(tree.node_feature, tree.node_threshold, strict=True)]


def write_tree_files(folder: Path, pair: TreePair) -> dict[str, str]:
    """Writes the four .mem files; returns their SHA-256 digests."""
    folder.mkdir(parents=True, exist_ok=True)
    texts = {
        "sel_nodes.mem": "".join(f"{w:08x}\n" for w in node_words(pair.selection)),
        "sel_leaves.mem": "".join(f"{int(v):02x}\n" for v in pair.selection.leaf_value),
        "conf_nodes.mem": "".join(f"{w:08x}\n" for w in node_words(pair.confidence)),
        "conf_leaves.mem": "".join(f"{int(v):02x}\n" for v in pair.confidence.leaf_value),
    }
    for name, text in texts.items():
        (folder / name).write_text(text)
    return {name: hashlib.sha256(text.encode()).hexdigest() for name, text in texts.items()}


def write_manifest(folder: Path, manifest: dict) -> None:
    (folder / MANIFEST).write_text(json.dumps(manifest, indent=2, sort_keys=False) + "\n")


def read_words(path: Path, count: int, limit: int) -> np.ndarray:
    if not path.is_file():
        raise InputError(f"{path}: no such file (a tree folder holds {', '.join(FILES)})")
    words = []
    for number, line in enumerate(path.read_text().split("\n"), start=1):
        text = line.split("//")[0].strip()
        if not text:
            continue
        try:
            value = int(text, 16)
        except ValueError:
            raise InputError(f"{path}:{number}: {text!r} is not a hex word") from None
        if not 0 <= value <= limit:
            raise InputError(f"{path}:{number}: {text} is out of range (at most {limit:#x})")
        words.append(value)
    if len(words) != count:
        raise InputError(f"{path}: {len(words)} words; expected {count}")
    return np.array(words, np.int64)


def read_tree_files(folder: Path) -> TreePair:
    folder = Path(folder)
    if not folder.is_dir():
        raise InputError(f"{folder}: not a folder of tree files")
    node_limit = (1 << (THRESHOLD_WIDTH + 3)) - 1

    def bank(nodes: str, leaves: str, leaf_limit: int) -> CompleteTree:
        words = read_words(folder / nodes, NODE_SLOTS, node_limit)
        values = read_words(folder / leaves, LEAF_SLOTS, leaf_limit)
        return CompleteTree(words >> THRESHOLD_WIDTH, words & ((1 << THRESHOLD_WIDTH) - 1), values)

    return TreePair(bank("sel_nodes.mem", "sel_leaves.mem", 1), bank("conf_nodes.mem", "conf_leaves.mem", 100))
