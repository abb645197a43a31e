# SPDX-License-Identifier: Apache-2.0
"""Grid search by cross-validation over held-out folds of a table (scene families, scenes or groups).

Every grid point is scored once on its predictions pooled over all held-out
folds, so a score may be any function of the whole table (a mean error, or
the precision and recall of a flag). With `cut`, the grid's depths are
scored from one fit at the largest depth (`truncate.py`).
"""

from __future__ import annotations

import itertools
from collections.abc import Callable

import numpy as np
from sklearn.model_selection import LeaveOneGroupOut

from .table import Table
from .truncate import predict_at_depth

Fit = Callable[[Table, dict], object]
Inputs = Callable[[object, Table], np.ndarray | list[np.ndarray]]
Score = Callable[[Table, np.ndarray], float]


def grid(space: dict) -> list[dict]:
    """Every combination, simplest (shallowest) first, so a tie goes to the simpler tree."""
    keys = list(space)
    return [dict(zip(keys, values, strict=True)) for values in itertools.product(*(space[k] for k in keys))]


def fold_labels(table: Table) -> tuple[np.ndarray, str]:
    """What the folds of a cross-validation on this table are: scene families where the table names two or
    more, else scenes if there are two or more, else augmentation groups."""
    if table.has_family_column and len(table.family_names) >= 2:
        return table.families, "family"  # type: ignore[return-value]
    if len(table.scene_names) >= 2:
        return table.scenes, "scene"
    return table.groups, "augmentation group"


def splits_by(labels: np.ndarray) -> list[tuple[np.ndarray, np.ndarray]]:
    return list(LeaveOneGroupOut().split(labels, groups=labels))


def as_columns(inputs: np.ndarray | list[np.ndarray]) -> list[np.ndarray]:
    return inputs if isinstance(inputs, list) else [inputs]


def predict_columns(model: object, inputs: list[np.ndarray], depth: int | None) -> np.ndarray:
    """(rows, columns): the model's prediction for each input matrix, cut at `depth` when given."""
    if depth is None:
        return np.column_stack([model.predict(x) for x in inputs])  # type: ignore[attr-defined]
    return np.column_stack([predict_at_depth(model, x, depth) for x in inputs])


def pooled(predicted: np.ndarray) -> np.ndarray:
    return predicted[:, 0] if predicted.shape[1] == 1 else predicted


def held_out_predictions_at(table: Table, params: dict, fit: Fit, inputs: Inputs) -> np.ndarray:
    """One grid point's predictions for every row, each by a model that never saw the row's fold."""
    out: np.ndarray | None = None
    for train_idx, test_idx in splits_by(fold_labels(table)[0]):
        test = table.subset(test_idx)
        model = fit(table.subset(train_idx), params)
        got = predict_columns(model, as_columns(inputs(model, test)), None)
        if out is None:
            out = np.zeros((len(table.names), got.shape[1]), got.dtype)
        out[test_idx] = got
    assert out is not None
    return pooled(out)


def grid_predictions(table: Table, space: dict, fit: Fit, inputs: Inputs, cut: bool) -> list[tuple[dict, np.ndarray]]:
    """Every grid point with its held-out predictions, in grid order."""
    points = grid(space)
    if cut and "max_depth" in space:
        # One fit per point of the other parameters, at the largest depth; every smaller depth read from it.
        depths = sorted(space["max_depth"])
        deepest = depths[-1]
        fitted = [p for p in points if p["max_depth"] == deepest]
        plan = [(p, [(d, {**p, "max_depth": d}) for d in depths]) for p in fitted]
    else:
        plan = [(p, [(None, p)]) for p in points]
    results: dict[int, np.ndarray] = {}
    index = {tuple(sorted(p.items())): i for i, p in enumerate(points)}
    for train_idx, test_idx in splits_by(fold_labels(table)[0]):
        train, test = table.subset(train_idx), table.subset(test_idx)
        for fit_params, reads in plan:
            model = fit(train, fit_params)
            columns = as_columns(inputs(model, test))
            for depth, params in reads:
                got = predict_columns(model, columns, depth)
                key = index[tuple(sorted(params.items()))]
                if key not in results:
                    results[key] = np.zeros((len(table.names), got.shape[1]), np.float64)
                results[key][test_idx] = got
    return [(points[i], pooled(results[i])) for i in range(len(points))]


def cross_validate(table: Table, space: dict, fit: Fit, inputs: Inputs, score: Score, cut: bool = False) -> tuple[dict, float]:
    """The grid point with the lowest score of its pooled held-out predictions (the first one on a tie)."""
    best, best_score = None, np.inf
    for params, predicted in grid_predictions(table, space, fit, inputs, cut):
        value = score(table, predicted)
        if value < best_score - 1e-9:
            best, best_score = params, value
    assert best is not None
    return best, float(best_score)
