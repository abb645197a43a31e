# SPDX-License-Identifier: Apache-2.0
"""A fitted tree cut at a smaller depth, to score every max_depth of a grid from one fit.

scikit-learn grows a tree greedily node by node, so the tree fitted with
max_depth = d is the deeper tree cut at depth d, except where two features
split a node equally well and its random feature order breaks the tie (the
order depends on how many nodes were split before). The evaluation's inner
cross-validations use the cut trees to save four fits in five; the final
trees are always fitted at their own depth.
"""

from __future__ import annotations

import numpy as np


def nodes_at_depth(estimator: object, x: np.ndarray, depth: int) -> np.ndarray:
    """The node each row reaches after at most `depth` decisions (earlier if it meets a leaf)."""
    tree = estimator.tree_  # type: ignore[attr-defined]
    # scikit-learn compares float32 features with float64 thresholds; so does this.
    values = np.asarray(x, np.float32).astype(np.float64)
    rows = np.arange(values.shape[0])
    node = np.zeros(values.shape[0], np.int64)
    for _ in range(depth):
        leaf = tree.children_left[node] == -1
        right = values[rows, np.maximum(tree.feature[node], 0)] > tree.threshold[node]
        child = np.where(right, tree.children_right[node], tree.children_left[node])
        node = np.where(leaf, node, child)
    return node


def predict_at_depth(estimator: object, x: np.ndarray, depth: int) -> np.ndarray:
    """What `estimator` cut at `depth` predicts: the class of largest weight, or the mean (median) of a regressor."""
    value = estimator.tree_.value[nodes_at_depth(estimator, x, depth)]  # type: ignore[attr-defined]
    if hasattr(estimator, "classes_"):
        return estimator.classes_[np.argmax(value[:, 0, :], axis=1)]  # type: ignore[attr-defined]
    return value[:, 0, 0]
