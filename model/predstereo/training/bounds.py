"""How much any predictor on these four features could win on this table: the numbers behind the targets.

* the oracle gap: what a perfect predictor wins over each single algorithm;
* a depth-5 tree trained on the very frames it is scored on (the whole
  table, and each scene on its own): no held-out predictor on the same
  features and depth does better than these, so when they miss a target the
  features, not the fitting, are what is short.
"""

from __future__ import annotations

import numpy as np

from .fit import fit_selection, grid
from .table import Table

# The yardstick: within this share of the gap between the best single algorithm and the perfect predictor.
TARGET_GAP_SHARE = 0.25
# A depth-5 tree grown to single frames, every criterion and weighting of the training grid; the best of them counts.
ORACLE_GRID = {"max_depth": [5], "min_samples_leaf": [1], "criterion": ["gini", "entropy"], "weighting": ["gap", "none"]}


def group_means(table: Table, values: np.ndarray) -> dict[str, float]:
    out = {g: float(values[table.groups == g].mean()) for g in table.group_names}
    out["mean"] = float(np.mean([out[g] for g in table.group_names]))
    return out


def in_sample_label(table: Table) -> np.ndarray:
    """The labels of the best depth-5 tree fitted to the frames it is then scored on."""
    if len(set(table.label.tolist())) < 2:
        return np.full(len(table.names), table.label[0])
    candidates = [fit_selection(table, params).predict(table.x) for params in grid(ORACLE_GRID)]
    return min(candidates, key=lambda label: float(table.chosen_error(label).mean()))


def in_sample_error(table: Table) -> np.ndarray:
    return table.chosen_error(in_sample_label(table))


def per_scene_in_sample(table: Table) -> np.ndarray:
    errors = np.zeros(len(table.names))
    for scene in table.scene_names:
        index = np.flatnonzero(table.scenes == scene)
        errors[index] = in_sample_error(table.subset(index))
    return errors


def crucial_accuracy(table: Table, label: np.ndarray, margin: float) -> float | None:
    crucial = table.gap > margin
    return float(100 * (label[crucial] == table.label[crucial]).mean()) if crucial.any() else None


def bounds(table: Table, crucial_margin: float) -> dict:
    cnn, sgm = group_means(table, table.err_a), group_means(table, table.err_b)
    perfect = group_means(table, np.minimum(table.err_a, table.err_b))
    best_single = min(cnn["mean"], sgm["mean"])
    return {
        "oracle_gap_vs_cnn": {g: cnn[g] - perfect[g] for g in cnn},
        "oracle_gap_vs_sgm": {g: sgm[g] - perfect[g] for g in sgm},
        "target_mean": perfect["mean"] + TARGET_GAP_SHARE * (best_single - perfect["mean"]),
        "depth5_trained_on_test_table": group_means(table, in_sample_error(table)),
        "depth5_trained_on_test_table_crucial_accuracy": crucial_accuracy(table, in_sample_label(table), crucial_margin),
        "depth5_trained_on_each_test_scene": group_means(table, per_scene_in_sample(table)),
    }
