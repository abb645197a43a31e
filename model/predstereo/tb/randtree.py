# SPDX-License-Identifier: Apache-2.0
"""Random trees for regressions: scikit-learn fits on random data, and arbitrary complete trees."""

from __future__ import annotations

import numpy as np
from sklearn.tree import DecisionTreeClassifier, DecisionTreeRegressor

from ..export import confidence_tree, selection_tree
from ..tree import LEAF_SLOTS, NODE_SLOTS, THRESHOLD_MAX, CompleteTree
from ..treefiles import TreePair


def clustered_features(rng: np.random.Generator, n: int) -> np.ndarray:
    """Feature rows in clusters, so fitted thresholds fall between close values."""
    centres = rng.integers(0, 1 << 20, (8, 4))
    return np.clip(centres[rng.integers(0, 8, n)] + rng.integers(-64, 64, (n, 4)), 0, THRESHOLD_MAX)


def fitted_trees(rng: np.random.Generator, samples: int = 300) -> tuple[DecisionTreeClassifier, DecisionTreeRegressor, np.ndarray]:
    x = clustered_features(rng, samples)
    weights = rng.normal(size=4)
    label = (x @ weights + rng.normal(0, 2e5, samples) > np.median(x @ weights)).astype(int)
    depth = int(rng.integers(1, 6))
    seed = int(rng.integers(1 << 30))
    sel = DecisionTreeClassifier(max_depth=depth, random_state=seed).fit(x, label)
    conf_x = np.column_stack([x, sel.predict(x)])
    conf = DecisionTreeRegressor(max_depth=5, random_state=seed).fit(conf_x, rng.uniform(0, 100, samples))
    return sel, conf, x


def fitted_pair(rng: np.random.Generator) -> tuple[TreePair, DecisionTreeClassifier, DecisionTreeRegressor, np.ndarray]:
    sel, conf, x = fitted_trees(rng)
    return TreePair(selection_tree(sel), confidence_tree(conf)), sel, conf, x


def arbitrary_tree(rng: np.random.Generator, leaf_max: int) -> CompleteTree:
    """Any register contents: features 0..7 (5..7 read as 0), any thresholds, any leaves."""
    thresholds = np.where(rng.random(NODE_SLOTS) < 0.2, rng.choice([0, 1, THRESHOLD_MAX], NODE_SLOTS),
                          rng.integers(0, THRESHOLD_MAX + 1, NODE_SLOTS))
    return CompleteTree(rng.integers(0, 8, NODE_SLOTS), thresholds, rng.integers(0, leaf_max + 1, LEAF_SLOTS))


def boundary_vectors(tree: CompleteTree, base: np.ndarray, with_label: bool = True) -> np.ndarray:
    """For every node slot testing a real feature: its threshold t at t-1, t and t+1."""
    rows = []
    for slot in range(NODE_SLOTS):
        feature, t = int(tree.node_feature[slot]), int(tree.node_threshold[slot])
        if feature > (4 if with_label else 3):
            continue
        for value in (t - 1, t, t + 1):
            row = base[len(rows) % len(base)].copy()
            row[feature] = min(max(value, 0), 1 if feature == 4 else THRESHOLD_MAX)
            rows.append(row)
    return np.array(rows, np.int64).reshape(-1, base.shape[1])



# A FEATURES = 6 tree (TEXTURE = 1) reads T_L and T_R from the bus's last two features as slots 5 and 6.
TEXTURE_SLOTS = (5, 6)


def bus_slots(features: int) -> list[int]:
    """The slots a tree's feature bus carries, in bus order: 0..3, then 5 and 6 with FEATURES = 6."""
    return [0, 1, 2, 3, *(TEXTURE_SLOTS if features == 6 else ())]


def with_texture_slots(tree: CompleteTree, x: np.ndarray, rng: np.random.Generator, per_slot: int = 4) -> np.ndarray:
    """Rows of slots 0..4 with random slots 5 and 6 added, and for up to `per_slot` nodes testing each of
    them, three rows at its threshold t - 1, t and t + 1."""
    x = np.column_stack([x, rng.integers(0, THRESHOLD_MAX + 1, (len(x), len(TEXTURE_SLOTS)))])
    for slot in TEXTURE_SLOTS:
        for node in np.flatnonzero(tree.node_feature == slot)[:per_slot]:
            t = int(tree.node_threshold[node])
            rows = x[:3].copy()
            rows[:, slot] = np.clip([t - 1, t, t + 1], 0, THRESHOLD_MAX)
            x = np.concatenate([x, rows])
    return x
