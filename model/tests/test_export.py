# SPDX-License-Identifier: Apache-2.0
"""The exported tree decides exactly as scikit-learn's predict on integer inputs (four features, or six with
the texture in slots 5 and 6), and bad trees or names are refused."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
from predstereo.errors import InputError
from predstereo.export import confidence_tree, export_trees, selection_tree
from predstereo.predictor import needs_texture, predict
from predstereo.tb.randtree import clustered_features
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


TEXTURE = ("B_L", "K_L", "B_R", "K_R", "T_L", "T_R")


def six_feature_pair(seed: int) -> tuple[DecisionTreeClassifier, DecisionTreeRegressor, np.ndarray]:
    """Trees on B_L, K_L, B_R, K_R, T_L, T_R whose decisions hang on the texture."""
    rng = np.random.default_rng(seed)
    x = np.column_stack([clustered_features(rng, 400), rng.integers(0, 1 << 20, (400, 2))])
    label = ((x[:, 4] > x[:, 5]) ^ (x[:, 0] > 600_000)).astype(int)
    sel = DecisionTreeClassifier(max_depth=5, random_state=seed).fit(x, label)
    conf_x = np.column_stack([x, sel.predict(x)])
    conf = DecisionTreeRegressor(max_depth=4, random_state=seed).fit(conf_x, np.where(x[:, 5] > 500_000, 90.0, 20.0) + 5 * label)
    return sel, conf, x


@pytest.mark.parametrize("seed", range(6))
def test_six_feature_trees_map_texture_to_slots_5_and_6_and_decide_as_sklearn(seed: int) -> None:
    sel, conf, x = six_feature_pair(seed)
    pair = TreePair(selection_tree(sel, features=TEXTURE), confidence_tree(conf, features=(*TEXTURE, "label")))
    used = set(sel.tree_.feature[sel.tree_.feature >= 0].tolist())
    assert {4, 5} & used and set(pair.selection.node_feature.tolist()) & {5, 6}
    assert not set(pair.selection.node_feature.tolist()) & {4, 7}  # the label column and slot 7 are never tested there
    rng = np.random.default_rng(200 + seed)
    probe = np.concatenate([x, np.column_stack([clustered_features(rng, 300), rng.integers(0, 1 << 20, (300, 2))]),
                            boundary_points(sel, x, 6)])
    got = predict(pair, probe[:, :4], texture=probe[:, 4:])
    assert np.array_equal(got.label, sel.predict(probe))
    want = np.floor(conf.predict(np.column_stack([probe, got.label])) + 0.5).astype(np.int64)
    assert np.array_equal(got.confidence, want)
    # Without T (a TEXTURE = 0 build reads 0 there) the same tree decides otherwise somewhere.
    assert not np.array_equal(predict(pair, probe[:, :4]).label, got.label)


def test_confidence_label_column_goes_to_slot_4_wherever_it_is() -> None:
    rng = np.random.default_rng(5)
    x = clustered_features(rng, 300)
    label = rng.integers(0, 2, 300)
    conf = DecisionTreeRegressor(max_depth=2, random_state=0).fit(np.column_stack([label, x]), 100.0 * label)
    tree = confidence_tree(conf, features=("label", "B_L", "K_L", "B_R", "K_R"))
    assert tree.node_feature[0] == 4
    assert set(tree.evaluate(np.column_stack([x, label])).tolist()) == {0, 100}


def test_exporter_refuses_names_the_hardware_does_not_have() -> None:
    rng = np.random.default_rng(6)
    x = clustered_features(rng, 300)
    y = rng.integers(0, 2, 300)
    sel = DecisionTreeClassifier(max_depth=3, random_state=0).fit(x, y)
    for names, words in ((("B_L", "K_L", "B_R", "contrast_L"), "unknown feature 'contrast_L'"),
                         (("B_L", "K_L", "B_R", "label"), "cannot test the label"),
                         (("B_L", "K_L", "B_L", "K_R"), "named twice"),
                         (("B_L", "K_L", "B_R"), "trained on 4 features, but 3 are named")):
        with pytest.raises(InputError, match=words):
            selection_tree(sel, features=names)
    conf = DecisionTreeRegressor(max_depth=3, random_state=0).fit(np.column_stack([x, y, y]), rng.uniform(0, 100, 300))
    with pytest.raises(InputError, match="trained on 6 features, but 5 are named"):
        confidence_tree(conf)
    with pytest.raises(InputError, match="unknown feature 'T_X'"):
        confidence_tree(conf, features=("B_L", "K_L", "B_R", "K_R", "label", "T_X"))


def test_exporter_takes_the_names_a_dataframe_gave_and_refuses_others(tmp_path: Path) -> None:
    pandas = pytest.importorskip("pandas")
    sel, conf, x = six_feature_pair(1)
    frame = pandas.DataFrame(x, columns=list(TEXTURE))
    named = DecisionTreeClassifier(max_depth=5, random_state=1).fit(frame, sel.predict(x))
    conf_frame = pandas.DataFrame(np.column_stack([x, named.predict(frame)]), columns=[*TEXTURE, "label"])
    named_conf = DecisionTreeRegressor(max_depth=4, random_state=1).fit(conf_frame, conf.predict(conf_frame.to_numpy()))
    export_trees(named, named_conf, tmp_path, "dataframe")
    manifest = json.loads((tmp_path / "manifest.json").read_text())
    assert manifest["features"] == {"selection": list(TEXTURE), "confidence": [*TEXTURE, "label"]}
    with pytest.raises(InputError, match="fitted on columns"):
        selection_tree(named, features=("K_L", "B_L", "B_R", "K_R", "T_L", "T_R"))


def test_manifest_records_six_features_and_keeps_four(tmp_path: Path) -> None:
    sel, conf, _ = six_feature_pair(2)
    export_trees(sel, conf, tmp_path / "six", "six", features=TEXTURE)
    assert json.loads((tmp_path / "six" / "manifest.json").read_text())["features"] == {
        "selection": list(TEXTURE), "confidence": [*TEXTURE, "label"]}
    assert needs_texture(read_tree_files(tmp_path / "six"))
    four_sel, four_conf, _ = fitted_pair(2)
    export_trees(four_sel, four_conf, tmp_path / "four", "four")
    assert json.loads((tmp_path / "four" / "manifest.json").read_text())["features"] == {
        "selection": ["B_L", "K_L", "B_R", "K_R"], "confidence": ["B_L", "K_L", "B_R", "K_R", "label"]}
    assert not needs_texture(read_tree_files(tmp_path / "four"))
    with pytest.raises(InputError, match="trained on 6 features, but 4 are named"):
        export_trees(sel, conf, tmp_path / "bad", "bad")
    assert not (tmp_path / "bad").exists()  # refused before a file is written
