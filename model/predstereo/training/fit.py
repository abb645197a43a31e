# SPDX-License-Identifier: Apache-2.0
"""Fitting the two trees, with hyper-parameters chosen by cross-validation over held-out scenes.

What the selection tree is for is a low mean error, not a high accuracy: a
frame where the two algorithms differ by 30 points matters 300 times more
than one where they differ by 0.1. So each grid point is scored by the mean
3-pixel error of the algorithm it picks on the held-out folds, and the grid
offers sample weights proportional to that gap beside plain counts.

The folds are the scenes whenever the table has at least two: every crop,
scale and augmentation of a scene stays on one side of a split, so the
chosen hyper-parameters are the ones that generalise to an unseen scene.
With one scene, the folds fall back to the augmentation groups.

The confidence tree takes the four features and the label and predicts
100 minus the error of *that* algorithm: in the hardware it is asked about
the algorithm the selection tree chose, right or wrong, so it learns both
answers for every frame (two rows per frame, one per label).
"""

from __future__ import annotations

import itertools
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from sklearn.model_selection import LeaveOneGroupOut
from sklearn.tree import DecisionTreeClassifier, DecisionTreeRegressor

from .table import Table

SEED = 0
# The smallest weight a frame gets, so that a leaf of frames the two algorithms tie on still has a majority.
WEIGHT_FLOOR = 0.01
SELECTION_GRID = {
    "max_depth": [1, 2, 3, 4, 5],
    "min_samples_leaf": [1, 5, 10, 20],
    "criterion": ["gini", "entropy"],
    "weighting": ["gap", "none"],
}
# The confidence is judged by its mean absolute error, which the median of a leaf (absolute_error) minimises.
CONFIDENCE_GRID = {"max_depth": [1, 2, 3, 4, 5], "min_samples_leaf": [1, 5, 10, 20], "criterion": ["squared_error", "absolute_error"]}


def grid(space: dict) -> list[dict]:
    """Every combination, simplest (shallowest) first, so a tie goes to the simpler tree."""
    keys = list(space)
    return [dict(zip(keys, values, strict=True)) for values in itertools.product(*(space[k] for k in keys))]


def fold_labels(table: Table) -> tuple[np.ndarray, str]:
    """What the folds of a cross-validation on this table are: scenes if there are two or more, else groups."""
    if len(table.scene_names) >= 2:
        return table.scenes, "scene"
    return table.groups, "augmentation group"


def splits_by(labels: np.ndarray) -> list[tuple[np.ndarray, np.ndarray]]:
    return list(LeaveOneGroupOut().split(labels, groups=labels))


def sample_weights(table: Table, weighting: str) -> np.ndarray:
    if weighting == "gap":
        return np.maximum(table.gap, WEIGHT_FLOOR)
    if weighting == "none":
        return np.ones(len(table.names))
    raise ValueError(f"unknown weighting {weighting!r}")


def fit_selection(table: Table, params: dict, features: str = "x") -> DecisionTreeClassifier:
    """A selection tree on the hardware features (`x`) or on every feature PredictAll may use (`x_all`)."""
    tree_params = {k: v for k, v in params.items() if k != "weighting"}
    model = DecisionTreeClassifier(random_state=SEED, **tree_params)
    return model.fit(getattr(table, features), table.label, sample_weight=sample_weights(table, params.get("weighting", "none")))


def confidence_rows(table: Table) -> tuple[np.ndarray, np.ndarray]:
    """Every frame twice: asked about A (label 0) and about B (label 1), with that algorithm's confidence."""
    n = len(table.names)
    inputs = np.vstack([np.column_stack([table.x, np.zeros(n, np.int64)]), np.column_stack([table.x, np.ones(n, np.int64)])])
    return inputs, np.concatenate([100.0 - table.err_a, 100.0 - table.err_b])


def fit_confidence(table: Table, params: dict) -> DecisionTreeRegressor:
    inputs, target = confidence_rows(table)
    return DecisionTreeRegressor(random_state=SEED, **params).fit(inputs, target)


def cross_validate(table: Table, space: dict, score: Callable[[Table, dict, Table], float]) -> tuple[dict, float]:
    """The grid point with the lowest score pooled over the held-out folds (first one on a tie)."""
    labels, _ = fold_labels(table)
    splits = [(table.subset(tr), table.subset(te)) for tr, te in splits_by(labels)]
    best, best_score = None, np.inf
    for params in grid(space):
        total = sum(score(train, params, test) for train, test in splits)
        mean = total / len(table.names)
        if mean < best_score - 1e-9:
            best, best_score = params, mean
    assert best is not None
    return best, float(best_score)


def selection_loss(features: str) -> Callable[[Table, dict, Table], float]:
    def loss(train: Table, params: dict, test: Table) -> float:
        if len(set(train.label.tolist())) < 2:
            guess = np.full(len(test.names), train.label[0])
        else:
            guess = fit_selection(train, params, features).predict(getattr(test, features))
        return float(test.chosen_error(guess).sum())

    return loss


def confidence_loss(train: Table, params: dict, test: Table) -> float:
    inputs, target = confidence_rows(test)
    return float(np.abs(fit_confidence(train, params).predict(inputs) - target).sum()) / 2


def choose_selection(table: Table, features: str = "x") -> tuple[dict, float]:
    """Hyper-parameters of the lowest held-out mean chosen error, and that error (%)."""
    return cross_validate(table, SELECTION_GRID, selection_loss(features))


def choose_confidence(table: Table) -> tuple[dict, float]:
    """Hyper-parameters of the lowest held-out mean absolute confidence error, and that error (points)."""
    return cross_validate(table, CONFIDENCE_GRID, confidence_loss)


@dataclass(frozen=True)
class Fitted:
    selection: DecisionTreeClassifier
    confidence: DecisionTreeRegressor
    selection_params: dict
    confidence_params: dict
    selection_cv_error: float
    confidence_cv_mae: float
    folds: str


def fit_trees(table: Table) -> Fitted:
    sel_params, sel_score = choose_selection(table)
    conf_params, conf_score = choose_confidence(table)
    return Fitted(fit_selection(table, sel_params), fit_confidence(table, conf_params), sel_params, conf_params,
                  sel_score, conf_score, fold_labels(table)[1])
