# SPDX-License-Identifier: Apache-2.0
"""How much any predictor on each feature set could win on this table: the numbers behind the targets.

* the oracle gap: what a perfect predictor wins over each single algorithm;
* for each feature set (the paper's four, the six with texture, PredictAll's),
  a depth-5 tree trained on the very frames it is scored on (the whole
  table, and each scene on its own). CART is greedy, so this is not a proven
  optimum, but a tree that has seen its test frames is the most a held-out
  tree of the same depth on the same features can hope to match: when it
  misses a target, the features, not the fitting, are what is short;
* the same for `low_conf` on the hardware sets: a depth-5 confidence tree
  fitted for its flag (`confidence.py`, every criterion and weight of its
  grid, leaves of 1) on the whole table, asked about the in-sample selection
  tree's label.

The target of the issue that set them: close at least `TARGET_GAP_SHARE` of
the gap, i.e. a mean error at most the better single algorithm's minus that
share of its distance to the perfect predictor.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from .confidence import CONFIDENCE_GRIDS, confidence_inputs, fit_confidence, flag_balance, targets
from .feature_sets import PAPER, TEXTURE, predict_all_features
from .fit import fit_selection, grid
from .table import INTEGER_FEATURES, Table

# The yardstick: within this share of the gap between the best single algorithm and the perfect predictor.
TARGET_GAP_SHARE = 0.25
# A depth-5 tree grown to single frames, every criterion and weighting of the training grid; the best of them counts.
ORACLE_GRID = {"max_depth": [5], "min_samples_leaf": [1], "criterion": ["gini", "entropy"], "weighting": ["gap", "none"]}


def in_sample_label(table: Table, features: Sequence[str] = PAPER) -> np.ndarray:
    """The labels of the best depth-5 tree on `features` fitted to the frames it is then scored on."""
    if len(set(table.label.tolist())) < 2:
        return np.full(len(table.names), table.label[0])
    x = table.matrix(features)
    candidates = [fit_selection(table, params, features).predict(x) for params in grid(ORACLE_GRID)]
    return min(candidates, key=lambda label: float(table.chosen_error(label).mean()))


def low_conf_in_sample(table: Table, label: np.ndarray, features: Sequence[str] = PAPER,
                       conf_min: int = 50) -> dict[str, float | None]:
    """Precision and recall (%) of the in-sample `low_conf` of the best-balanced depth-5 confidence tree."""
    space = {**CONFIDENCE_GRIDS["low_conf"], "max_depth": [5], "min_samples_leaf": [1]}
    rows = np.arange(len(table.names))
    deserved = targets(table)[rows, label] < conf_min
    best: tuple[float, dict[str, float | None]] = (-1.0, {"precision": None, "recall": None})
    inputs = confidence_inputs(table, features)
    for params in grid(space):
        predicted = np.column_stack([fit_confidence(table, params, features).predict(x) for x in inputs])
        flagged = np.floor(predicted[rows, label] + 0.5) < conf_min
        hits = int((flagged & deserved).sum())
        figures = {"precision": float(100 * hits / flagged.sum()) if flagged.any() else None,
                   "recall": float(100 * hits / deserved.sum()) if deserved.any() else None}
        balance = flag_balance(flagged, deserved)
        if balance > best[0]:
            best = (balance, figures)
    return best[1]


def per_scene_in_sample(table: Table, features: Sequence[str]) -> np.ndarray:
    errors = np.zeros(len(table.names))
    for scene in table.scene_names:
        index = np.flatnonzero(table.scenes == scene)
        part = table.subset(index)
        errors[index] = part.chosen_error(in_sample_label(part, features))
    return errors


def bound_sets(table: Table) -> dict[str, tuple[str, ...]]:
    return {"paper": PAPER, **({"texture": TEXTURE} if table.has_texture else {}), "predict_all": predict_all_features(table)}


def feature_set_bounds(table: Table, features: Sequence[str], crucial_margin: float) -> dict:
    whole = in_sample_label(table, features)
    hardware = all(name in INTEGER_FEATURES for name in features)
    return {
        "features": list(features),
        "depth5_trained_on_test_table": table.per_group(table.chosen_error(whole)),
        "depth5_trained_on_test_table_crucial_accuracy": table.crucial_accuracy(whole, crucial_margin),
        "depth5_trained_on_each_test_scene": table.per_group(per_scene_in_sample(table, features)),
        # The confidence tree is hardware; PredictAll's float features have no confidence tree to bound.
        "low_conf_depth5_trained_on_test_table":
            low_conf_in_sample(table, np.asarray(whole, np.int64), features) if hardware else None,
    }


def bounds(table: Table, crucial_margin: float) -> dict:
    cnn, sgm = table.per_group(table.err_a), table.per_group(table.err_b)
    perfect = table.per_group(np.minimum(table.err_a, table.err_b))
    best_single = min(cnn["mean"], sgm["mean"])
    return {
        "oracle_gap_vs_cnn": {g: cnn[g] - perfect[g] for g in cnn},
        "oracle_gap_vs_sgm": {g: sgm[g] - perfect[g] for g in sgm},
        "target_gap_share": TARGET_GAP_SHARE,
        "target_mean": best_single - TARGET_GAP_SHARE * (best_single - perfect["mean"]),
        "feature_sets": {name: feature_set_bounds(table, features, crucial_margin)
                         for name, features in bound_sets(table).items()},
    }
