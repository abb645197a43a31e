# SPDX-License-Identifier: Apache-2.0
"""Fitting the two trees, with hyper-parameters chosen by cross-validation over held-out scene families.

What the selection tree is for is a low mean error, not a high accuracy: a
frame where the two algorithms differ by 30 points matters 300 times more
than one where they differ by 0.1. So each grid point is scored by the mean
3-pixel error of the algorithm it picks on the held-out folds, and the grid
offers sample weights proportional to that gap beside plain counts. Every
depth of the grid is scored from one fit at depth 5 cut down (`truncate.py`,
five times cheaper; the same trees up to how ties between equally good
splits are broken).

The folds are the scene families whenever the table names them (two or
more): every crop, scale and augmentation of a scene, and every sibling
view of the same place, stays on one side of a split, so the chosen
hyper-parameters are the ones that generalise to an unseen place. A table
without a family column folds by scene; one of a single scene by
augmentation group.

The confidence tree takes the features and the label and predicts 100 minus
the error of *that* algorithm: in the hardware it is asked about the
algorithm the selection tree chose, right or wrong, so it learns both
answers for every frame (two rows per frame, one per label). Two objectives
(`CONFIDENCE_OBJECTIVES`): `mae`, the paper's, a tree of the lowest held-out
mean absolute error; and `low_conf`, a tree whose `low_conf` flag is right,
see `confidence.py`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from sklearn.tree import DecisionTreeClassifier, DecisionTreeRegressor

from ..constants import FEATURE_NAMES
from .confidence import CONFIDENCE_GRIDS, DEFAULT_OBJECTIVE, SEED, confidence_inputs, confidence_rows, confidence_score, fit_confidence
from .search import cross_validate, fold_labels, grid, held_out_predictions_at, splits_by
from .table import Table

__all__ = [
    "CONFIDENCE_GRID",
    "SEED",
    "SELECTION_GRID",
    "Fitted",
    "choose_confidence",
    "choose_selection",
    "confidence_rows",
    "fit_confidence",
    "fit_selection",
    "fit_trees",
    "fold_labels",
    "grid",
    "sample_weights",
    "splits_by",
]

# The smallest weight a frame gets, so that a leaf of frames the two algorithms tie on still has a majority.
WEIGHT_FLOOR = 0.01
SELECTION_GRID = {
    "max_depth": [1, 2, 3, 4, 5],
    "min_samples_leaf": [1, 5, 10, 20],
    "criterion": ["gini", "entropy"],
    "weighting": ["gap", "none"],
}
CONFIDENCE_GRID = CONFIDENCE_GRIDS["mae"]
# PredictAll's floats are a reference, not hardware: a coarser pruning grid halves the evaluation's dearest search.
PREDICT_ALL_GRID = {**SELECTION_GRID, "min_samples_leaf": [1, 10]}


def sample_weights(table: Table, weighting: str) -> np.ndarray:
    if weighting == "gap":
        return np.maximum(table.gap, WEIGHT_FLOOR)
    if weighting == "none":
        return np.ones(len(table.names))
    raise ValueError(f"unknown weighting {weighting!r}")


def fit_selection(table: Table, params: dict, features: Sequence[str] = FEATURE_NAMES) -> DecisionTreeClassifier:
    """A selection tree on the named feature columns (the paper's four by default)."""
    tree_params = {k: v for k, v in params.items() if k != "weighting"}
    model = DecisionTreeClassifier(random_state=SEED, **tree_params)
    return model.fit(table.matrix(features), table.label, sample_weight=sample_weights(table, params.get("weighting", "none")))


def selection_score(table: Table, label: np.ndarray) -> float:
    """Mean 3-pixel error of the algorithms `label` picks."""
    return float(table.chosen_error(label).sum()) / len(table.names)


def choose_selection(table: Table, features: Sequence[str] = FEATURE_NAMES, space: dict | None = None,
                     cut: bool = True) -> tuple[dict, float]:
    """Hyper-parameters of the lowest held-out mean chosen error, and that error (%)."""
    return cross_validate(table, space or SELECTION_GRID, lambda train, params: fit_selection(train, params, features),
                          lambda model, test: test.matrix(features), selection_score, cut)


def choose_confidence(table: Table, features: Sequence[str] = FEATURE_NAMES, objective: str = DEFAULT_OBJECTIVE,
                      selection_params: dict | None = None, space: dict | None = None, cut: bool = True) -> tuple[dict, float]:
    """Hyper-parameters of the best held-out confidence score (`confidence_score`), and that score.

    The `low_conf` objective is scored on the algorithm the selection tree
    (`selection_params`, fitted on each inner training part) picks for each held-out frame."""
    chosen = None
    if objective != "mae":
        params = selection_params or {"max_depth": 1, "weighting": "none"}
        chosen = held_out_predictions_at(table, params, lambda train, p: fit_selection(train, p, features),
                                         lambda model, test: test.matrix(features))

    def predict_inputs(model: object, test: Table) -> list[np.ndarray]:
        return confidence_inputs(test, features)

    def score(test: Table, predicted: np.ndarray) -> float:
        return confidence_score(test, predicted, objective, chosen)

    return cross_validate(table, space or CONFIDENCE_GRIDS[objective], lambda train, params: fit_confidence(train, params, features),
                          predict_inputs, score, cut)


@dataclass(frozen=True)
class Fitted:
    selection: DecisionTreeClassifier
    confidence: DecisionTreeRegressor
    selection_params: dict
    confidence_params: dict
    selection_cv_error: float
    confidence_cv_mae: float  # the objective's score: the mean absolute error (`mae`), 1 - min(precision, recall) (`low_conf`)
    folds: str
    features: tuple[str, ...] = FEATURE_NAMES
    confidence_objective: str = DEFAULT_OBJECTIVE


def fit_trees(table: Table, features: Sequence[str] = FEATURE_NAMES, confidence_objective: str = DEFAULT_OBJECTIVE) -> Fitted:
    sel_params, sel_score = choose_selection(table, features)
    conf_params, conf_score = choose_confidence(table, features, confidence_objective, sel_params)
    return Fitted(fit_selection(table, sel_params, features), fit_confidence(table, conf_params, features), sel_params, conf_params,
                  sel_score, conf_score, fold_labels(table)[1], tuple(features), confidence_objective)
