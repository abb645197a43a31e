# SPDX-License-Identifier: Apache-2.0
"""The confidence tree: rows, fitting, and the two objectives its hyper-parameters are chosen for.

The hardware's tree is fixed (a depth-5 regression tree, leaves 0..100,
the label as feature 4); what can change is what it is fitted to.

* `mae` (the paper's): the lowest held-out mean absolute error of the
  confidence. Frames below CONF_MIN are few (15 % of the committed table),
  so the error is smallest when the tree predicts them a little too high,
  and `low_conf` almost never fires.
* `low_conf`: a frame deserves `low_conf` when 100 minus its chosen
  algorithm's error is below CONF_MIN. The rows below CONF_MIN get the
  weight `low_weight * (rows above) / (rows below)`, so at `low_weight` 1
  both sides weigh the same; with the absolute error criterion a leaf then
  holds the weighted median, which is below CONF_MIN exactly when most of
  the leaf's weight is, so the split criterion works for the flag. The
  grid point whose held-out `low_conf` (on the algorithm the selection tree
  picks) has the best worse-of-precision-and-recall wins: the target is
  both above a bar, and F1 let the recall buy a precision far below it.
  The confidence values get worse for it (a larger mean absolute error).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from sklearn.tree import DecisionTreeRegressor

from ..constants import FEATURE_NAMES
from ..predictor import DEFAULT_CONF_MIN
from .table import Table

SEED = 0  # every tree's random_state (fit.py's too)
CONFIDENCE_OBJECTIVES = ("mae", "low_conf")
# `make train`'s objective; the shipped trees in rtl/init were fitted with it.
DEFAULT_OBJECTIVE = "mae"
CONFIDENCE_GRIDS = {
    # The confidence is judged by its mean absolute error, which the median of a leaf (absolute_error) minimises.
    "mae": {"max_depth": [1, 2, 3, 4, 5], "min_samples_leaf": [1, 5, 10, 20], "criterion": ["squared_error", "absolute_error"]},
    "low_conf": {"max_depth": [1, 2, 3, 4, 5], "min_samples_leaf": [5, 20], "criterion": ["absolute_error", "squared_error"],
                 "low_weight": [0.5, 1.0]},
}


def targets(table: Table) -> np.ndarray:
    """(n, 2): each frame's confidence if the label is 0 (the CNN) and if it is 1 (SGM)."""
    return np.column_stack([100.0 - table.err_a, 100.0 - table.err_b])


def confidence_inputs(table: Table, features: Sequence[str] = FEATURE_NAMES) -> list[np.ndarray]:
    """The tree's inputs for every frame asked about A (label 0) and about B (label 1)."""
    x = table.matrix(features)
    n = len(table.names)
    return [np.column_stack([x, np.full(n, label, np.int64)]) for label in (0, 1)]


def confidence_rows(table: Table, features: Sequence[str] = FEATURE_NAMES) -> tuple[np.ndarray, np.ndarray]:
    """Every frame twice: asked about A (label 0) and about B (label 1), with that algorithm's confidence."""
    return np.vstack(confidence_inputs(table, features)), targets(table).T.ravel()


def row_weights(target: np.ndarray, low_weight: float, conf_min: int = DEFAULT_CONF_MIN) -> np.ndarray:
    low = target < conf_min
    if not low.any() or low.all():
        return np.ones(len(target))
    return np.where(low, low_weight * (~low).sum() / low.sum(), 1.0)


def fit_confidence(table: Table, params: dict, features: Sequence[str] = FEATURE_NAMES) -> DecisionTreeRegressor:
    inputs, target = confidence_rows(table, features)
    tree_params = {k: v for k, v in params.items() if k != "low_weight"}
    weights = row_weights(target, params["low_weight"]) if "low_weight" in params else None
    return DecisionTreeRegressor(random_state=SEED, **tree_params).fit(inputs, target, sample_weight=weights)


def flag_balance(flagged: np.ndarray, deserved: np.ndarray) -> float:
    """The smaller of the flag's precision and recall (0..1) against the frames that deserve it; 1 when no
    frame deserves it and none is flagged."""
    if not flagged.any() and not deserved.any():
        return 1.0
    if not flagged.any() or not deserved.any():
        return 0.0
    hits = int((flagged & deserved).sum())
    return min(hits / int(flagged.sum()), hits / int(deserved.sum()))


def confidence_score(table: Table, predicted: np.ndarray, objective: str, chosen: np.ndarray | None = None,
                     conf_min: int = DEFAULT_CONF_MIN) -> float:
    """Lower is better. `predicted` (n, 2) is the tree's output asked about either algorithm; `chosen` the label
    the selection tree gives each frame (the `low_conf` objective only)."""
    if objective == "mae":
        return float(np.abs(predicted - targets(table)).sum()) / 2 / len(table.names)
    if objective == "low_conf":
        assert chosen is not None
        rows = np.arange(len(table.names))
        label = np.asarray(chosen, np.int64)
        # The hardware holds the leaf rounded to an integer.
        flagged = np.floor(predicted[rows, label] + 0.5) < conf_min
        deserved = targets(table)[rows, label] < conf_min
        return 1.0 - flag_balance(flagged, deserved)
    raise ValueError(f"unknown confidence objective {objective!r}")
