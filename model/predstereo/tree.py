# SPDX-License-Identifier: Apache-2.0
"""Decision trees as the hardware holds them (SPEC section 4).

`PlainTree` keeps a fitted scikit-learn tree as plain arrays (feature,
threshold, children, value), the way conifer does. `CompleteTree` is the
depth-5 heap the RTL holds: 31 node slots (children of i at 2i+1, 2i+2) and
32 leaf slots. Padding copies a shallow leaf into every leaf slot below it,
so the complete tree decides exactly as the original on every input.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from .errors import InputError

DEPTH = 5
NODE_SLOTS = (1 << DEPTH) - 1
LEAF_SLOTS = 1 << DEPTH
THRESHOLD_WIDTH = 20
THRESHOLD_MAX = (1 << THRESHOLD_WIDTH) - 1
FEATURE_SLOTS = 8  # x[5..7] read as 0
LABEL_FEATURE = 4
LEAF = -1


@dataclass(frozen=True)
class PlainTree:
    """A binary tree in scikit-learn's array form; `value[i]` is the leaf's output."""

    feature: np.ndarray
    threshold: np.ndarray
    children_left: np.ndarray
    children_right: np.ndarray
    value: np.ndarray

    def depth(self) -> int:
        def walk(node: int) -> int:
            if self.children_left[node] == LEAF:
                return 0
            return 1 + max(walk(int(self.children_left[node])), walk(int(self.children_right[node])))

        return walk(0)


@dataclass(frozen=True)
class CompleteTree:
    """The register contents of one bank: node features and integer thresholds, leaf values."""

    node_feature: np.ndarray    # (31,) 0..7
    node_threshold: np.ndarray  # (31,) 0..2^20-1; go left when x[feature] <= threshold
    leaf_value: np.ndarray      # (32,) label bit or confidence 0..100

    def leaf_index(self, x: np.ndarray) -> np.ndarray:
        """Leaf slot reached by each row of x (rows of up to 8 unsigned features), vectorised."""
        x = np.asarray(x, np.int64)
        if x.ndim == 1:
            x = x[None]
        padded = np.zeros((x.shape[0], FEATURE_SLOTS), np.int64)
        padded[:, : x.shape[1]] = x
        rows = np.arange(x.shape[0])
        node = np.zeros(x.shape[0], np.int64)
        for _ in range(DEPTH):
            right = padded[rows, self.node_feature[node]] > self.node_threshold[node]
            node = 2 * node + 1 + right
        return node - NODE_SLOTS

    def evaluate(self, x: np.ndarray) -> np.ndarray:
        return self.leaf_value[self.leaf_index(x)]


def from_sklearn(estimator: object) -> PlainTree:
    tree = estimator.tree_  # type: ignore[attr-defined]
    return PlainTree(
        tree.feature.copy(), tree.threshold.copy(), tree.children_left.copy(), tree.children_right.copy(), tree.value.copy()
    )


def integer_threshold(threshold: float, what: str) -> int:
    """On integer features `x <= t` is `x <= floor(t)`; the hardware compares 20-bit unsigned values."""
    value = math.floor(threshold)
    if not 0 <= value <= THRESHOLD_MAX:
        raise InputError(f"{what}: threshold {threshold} is outside 0..{THRESHOLD_MAX} (20 bits)")
    return value


def pad(tree: PlainTree, leaf_values: np.ndarray, slots: Sequence[int], what: str) -> CompleteTree:
    """The complete depth-5 form of `tree`, with `leaf_values[i]` the output of its node i;
    the tree's column j is the hardware's feature `slots[j]`."""
    depth = tree.depth()
    if depth > DEPTH:
        raise InputError(f"{what}: the tree is {depth} deep; the hardware holds depth {DEPTH} at most")
    node_feature = np.zeros(NODE_SLOTS, np.int64)
    node_threshold = np.zeros(NODE_SLOTS, np.int64)
    leaf_value = np.zeros(LEAF_SLOTS, np.int64)

    def place(node: int, slot: int, level: int) -> None:
        if tree.children_left[node] == LEAF:
            # A shallow leaf fills every leaf slot below its slot; the node
            # slots below it keep feature 0, threshold 0 and do not matter.
            first = slot
            for _ in range(DEPTH - level):
                first = 2 * first + 1
            span = 1 << (DEPTH - level)
            start = first - NODE_SLOTS
            leaf_value[start : start + span] = leaf_values[node]
            return
        column = int(tree.feature[node])
        if not 0 <= column < len(slots):
            raise InputError(f"{what}: node {node} tests column {column}, but only {len(slots)} features are named")
        node_feature[slot] = slots[column]
        node_threshold[slot] = integer_threshold(float(tree.threshold[node]), what)
        place(int(tree.children_left[node]), 2 * slot + 1, level + 1)
        place(int(tree.children_right[node]), 2 * slot + 2, level + 1)

    place(0, 0, 0)
    return CompleteTree(node_feature, node_threshold, leaf_value)
