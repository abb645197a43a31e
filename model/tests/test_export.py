# SPDX-License-Identifier: Apache-2.0
"""The exported tree decides exactly as scikit-learn's predict on integer inputs, and bad trees are refused."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from predstereo.errors import InputError
from predstereo.export import confidence_tree, export_trees, selection_tree
from predstereo.predictor import predict
from predstereo.sim.randtree import clustered_features
from predstereo.tree import THRESHOLD_MAX
from predstereo.treefiles import TreePair, read_tree_files
from sklearn.tree import DecisionTreeClassifier, DecisionTreeRegressor


def boundary_points(estimator: object, base: np.ndarray, n_features: int) -> np.ndarray:
    """Every threshold t at floor(t)-1, floor(t), floor(t)+1, on copies of base rows."""
    tree = estimator.tree_  # type: ignore[attr-defined]
    rows = []
    for node in np.flatnonzero(tree.children_left != -1):
        f, t = int(tree.feature[node]), math.floor(tree.threshold[node])
        for v in (t - 1, t, t + 1):
            row = base[len(rows) % len(base)].copy()
            row[f] = min(max(v, 0), THRESHOLD_MAX)
            rows.append(row[:n_features])
    return np.array(rows, np.int64)


def fitted_pair(seed: int, depth: int = 5) -> tuple[DecisionTreeClassifier, DecisionTreeRegressor, np.ndarray]:
    rng = np.random.default_rng(seed)
    x = clustered_features(rng, 400)
    label = (x[:, 0] + rng.integers(0, 300000, 400) > x[:, 2]).astype(int)
    sel = DecisionTreeClassifier(max_depth=depth, random_state=seed).fit(x, label)
    conf_x = np.column_stack([x, sel.predict(x)])
    conf = DecisionTreeRegressor(max_depth=depth, random_state=seed).fit(conf_x, rng.uniform(0, 100, 400))
    return sel, conf, x


@pytest.mark.parametrize("seed", range(20))
def test_exported_trees_decide_as_sklearn(seed: int) -> None:
    sel, conf, x = fitted_pair(seed, depth=int(np.random.default_rng(seed).integers(1, 6)))
    pair = TreePair(selection_tree(sel), confidence_tree(conf))
    rng = np.random.default_rng(100 + seed)
    probe = np.concatenate([x, clustered_features(rng, 500), boundary_points(sel, x, 4)])
    got = predict(pair, probe)
    assert np.array_equal(got.label, sel.predict(probe))
    conf_probe = np.column_stack([probe, got.label])
    conf_probe = np.concatenate([conf_probe, boundary_points(conf, np.column_stack([x, sel.predict(x)]), 5)])
    want = np.floor(conf.predict(conf_probe) + 0.5).astype(np.int64)
    assert np.array_equal(pair.confidence.evaluate(conf_probe), want)


def test_files_round_trip(tmp_path: Path) -> None:
    sel, conf, _x = fitted_pair(3)
    pair = export_trees(sel, conf, tmp_path, "random test data")
    again = read_tree_files(tmp_path)
    for a, b in ((pair.selection, again.selection), (pair.confidence, again.confidence)):
        assert np.array_equal(a.node_feature, b.node_feature)
        assert np.array_equal(a.node_threshold, b.node_threshold)
        assert np.array_equal(a.leaf_value, b.leaf_value)
    lines = (tmp_path / "sel_nodes.mem").read_text().split()
    assert len(lines) == 31 and all(len(w) == 8 for w in lines)
    assert len((tmp_path / "conf_leaves.mem").read_text().split()) == 32


def test_refusals() -> None:
    rng = np.random.default_rng(1)
    x = clustered_features(rng, 300)
    y2 = rng.integers(0, 2, 300)
    with pytest.raises(InputError, match="deep"):
        selection_tree(DecisionTreeClassifier(max_depth=8, random_state=0).fit(x, y2))
    with pytest.raises(InputError, match="3 classes"):
        selection_tree(DecisionTreeClassifier(max_depth=3).fit(x, rng.integers(0, 3, 300)))
    with pytest.raises(InputError, match="features"):
        selection_tree(DecisionTreeClassifier(max_depth=3).fit(np.column_stack([x, y2]), y2))
    with pytest.raises(InputError, match="outside"):
        selection_tree(DecisionTreeClassifier(max_depth=3).fit(x + (1 << 21), y2))
    with pytest.raises(InputError, match="percentages"):
        confidence_tree(DecisionTreeRegressor(max_depth=3).fit(x, rng.uniform(-20, 120, 300)))
    with pytest.raises(InputError, match="regressor where"):
        selection_tree(DecisionTreeRegressor(max_depth=3).fit(x, y2))
    with pytest.raises(InputError, match="classifier where"):
        confidence_tree(DecisionTreeClassifier(max_depth=3).fit(x, y2))
    with pytest.raises(InputError, match=r"features"):
        confidence_tree(DecisionTreeRegressor(max_depth=3).fit(np.column_stack([x, y2, y2, y2]), rng.uniform(0, 100, 300)))
    with pytest.raises(InputError, match="not a fitted"):
        selection_tree(object())


def test_shallow_leaf_fills_every_slot_below() -> None:
    rng = np.random.default_rng(2)
    x = clustered_features(rng, 200)
    stump = DecisionTreeClassifier(max_depth=1).fit(x, (x[:, 1] > np.median(x[:, 1])).astype(int))
    tree = selection_tree(stump)
    assert set(tree.leaf_value[:16]) == {stump.predict(x[x[:, 1] <= stump.tree_.threshold[0]][:1])[0]}
    assert len(set(tree.leaf_value[:16])) == 1 and len(set(tree.leaf_value[16:])) == 1
