"""Fitting the two trees, with hyper-parameters chosen by leave-one-group-out cross-validation."""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np
from sklearn.model_selection import LeaveOneGroupOut
from sklearn.tree import DecisionTreeClassifier, DecisionTreeRegressor

from .table import Table

SEED = 0
SELECTION_GRID = {"max_depth": [1, 2, 3, 4, 5], "min_samples_leaf": [1, 2, 4, 8], "criterion": ["gini", "entropy"]}
CONFIDENCE_GRID = {"max_depth": [1, 2, 3, 4, 5], "min_samples_leaf": [1, 2, 4, 8]}


def grid(space: dict) -> list[dict]:
    keys = list(space)
    return [dict(zip(keys, values, strict=True)) for values in itertools.product(*(space[k] for k in keys))]


def logo_splits(table: Table) -> list[tuple[np.ndarray, np.ndarray]]:
    return list(LeaveOneGroupOut().split(table.x, groups=table.groups))


def selection_model(params: dict) -> DecisionTreeClassifier:
    return DecisionTreeClassifier(random_state=SEED, **params)


def confidence_model(params: dict) -> DecisionTreeRegressor:
    return DecisionTreeRegressor(random_state=SEED, **params)


def confidence_inputs(x: np.ndarray, label: np.ndarray) -> np.ndarray:
    return np.column_stack([x, label])


@dataclass(frozen=True)
class Fitted:
    selection: DecisionTreeClassifier
    confidence: DecisionTreeRegressor
    selection_params: dict
    confidence_params: dict
    selection_cv_accuracy: float
    confidence_cv_mae: float


def choose_selection(table: Table) -> tuple[dict, float]:
    """The grid point with the best mean held-out accuracy; ties go to the simpler (earlier) tree."""
    best, best_score = None, -1.0
    splits = logo_splits(table)
    for params in grid(SELECTION_GRID):
        scores = [selection_model(params).fit(table.x[tr], table.label[tr]).score(table.x[te], table.label[te]) for tr, te in splits]
        if np.mean(scores) > best_score + 1e-12:
            best, best_score = params, float(np.mean(scores))
    return best or {}, best_score


def choose_confidence(table: Table) -> tuple[dict, float]:
    best, best_score = None, np.inf
    splits = logo_splits(table)
    inputs = confidence_inputs(table.x, table.label)
    for params in grid(CONFIDENCE_GRID):
        errors = [np.abs(confidence_model(params).fit(inputs[tr], table.confidence[tr]).predict(inputs[te]) - table.confidence[te]).mean()
                  for tr, te in splits]
        if np.mean(errors) < best_score - 1e-12:
            best, best_score = params, float(np.mean(errors))
    return best or {}, best_score


def fit_trees(table: Table) -> Fitted:
    sel_params, sel_score = choose_selection(table)
    conf_params, conf_score = choose_confidence(table)
    selection = selection_model(sel_params).fit(table.x, table.label)
    # The confidence tree learns from the true labels; in the hardware it sees the selection tree's.
    confidence = confidence_model(conf_params).fit(confidence_inputs(table.x, table.label), table.confidence)
    return Fitted(selection, confidence, sel_params, conf_params, sel_score, conf_score)
