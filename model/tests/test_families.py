# SPDX-License-Identifier: Apache-2.0
"""Scene families and texture columns in the table, family-wise splits, the learning curve, the confidence
objectives and the cut-depth grid search, on small fixtures."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest
from cli_run import predstereo
from predstereo.errors import InputError
from predstereo.paths import REPO_ROOT
from predstereo.training import held_out as held_out_module
from predstereo.training.breakdown import dataset_of
from predstereo.training.confidence import confidence_score, fit_confidence, flag_balance
from predstereo.training.feature_sets import PAPER, TEXTURE
from predstereo.training.fit import choose_confidence, choose_selection, fit_selection, fold_labels, splits_by
from predstereo.training.held_out import SetPlan, held_out_predictions
from predstereo.training.learning_curve import curve_sizes, draw_families, learning_curve
from predstereo.training.table import Table, load_table
from predstereo.training.truncate import predict_at_depth
from predstereo.treefiles import read_tree_files
from sklearn.tree import DecisionTreeClassifier, DecisionTreeRegressor

TABLE = REPO_ROOT / "data" / "default.csv"


def family_table(rng: np.random.Generator, families: int, scenes_per_family: int, per_scene: int, label_of: object) -> Table:
    """Frames of scenes grouped in families; a family's scenes share a fingerprint (siblings look alike), and
    T_L tells the label where `label_of(family, row)` says so. Three augmentation groups."""
    names, groups, scenes, family_col, x, texture, err_a, err_b = [], [], [], [], [], [], [], []
    for f in range(families):
        fingerprint = rng.integers(0, 100_000, 4)
        for s in range(scenes_per_family):
            for k in range(per_scene):
                row = fingerprint + rng.integers(0, 50, 4)
                t = rng.integers(0, 400_000, 2)
                label = int(label_of(f, t))  # type: ignore[operator]
                gap = rng.uniform(1, 20)
                base = rng.uniform(5, 70)
                names.append(f"f{f}s{s}_{k}")
                groups.append(("clean", "fog", "night")[k % 3])
                scenes.append(f"fam{f:02d}-scene{s}")
                family_col.append(f"fam{f:02d}")
                x.append(row)
                texture.append(t)
                err_a.append(base + gap * label)
                err_b.append(base + gap * (1 - label))
    x_arr, err_a_arr, err_b_arr = np.array(x, np.int64), np.array(err_a), np.array(err_b)
    label_arr = (err_b_arr < err_a_arr).astype(np.int64)
    return Table(names, np.array(groups), np.array(scenes), x_arr, np.zeros((len(names), 13)), err_a_arr, err_b_arr, label_arr,
                 100 - np.minimum(err_a_arr, err_b_arr), "synthetic", np.array(family_col), np.array(texture, np.int64), True)


SMALL_SCENES = ("kitti2015-000000", "kitti2015-000001", "middlebury2001-tsukuba", "middlebury2001-venus", "motorcycle")


def small_csv(path: Path, families: bool, texture: bool) -> Path:
    """Five scenes of the committed table, with made-up family (the two KITTI-2015 frames one family) and T columns."""
    with open(TABLE, newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["scene"] in SMALL_SCENES]
    columns = [c for c in rows[0] if c not in ("family", "T_L", "T_R")]
    if families:
        columns.insert(columns.index("scene") + 1, "family")
    if texture:
        columns[columns.index("N") + 1 : columns.index("N") + 1] = ["T_L", "T_R"]
    for i, r in enumerate(rows):
        r["family"] = "kitti2015" if r["scene"].startswith("kitti2015") else r["scene"]
        r["T_L"], r["T_R"] = str(1000 * (i % 97)), str(int(r["B_L"]) % 4099)
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=columns, extrasaction="ignore", lineterminator="\n")
        writer.writeheader()
        writer.writerows(rows)
    return path


def test_an_old_table_loads_with_every_scene_its_own_family_and_no_texture(tmp_path: Path) -> None:
    table = load_table(small_csv(tmp_path / "old.csv", families=False, texture=False))
    assert not table.has_family_column and not table.has_texture
    assert np.array_equal(table.families, table.scenes) and table.family_names == table.scene_names
    assert fold_labels(table)[1] == "scene"
    assert table.matrix(PAPER) is table.x
    with pytest.raises(InputError, match=r"no column T_L .*make dataset"):
        table.matrix(TEXTURE)
    with pytest.raises(InputError, match="not a feature"):
        table.column("nope")


def test_a_new_table_gives_its_families_and_integer_texture(tmp_path: Path) -> None:
    table = load_table(small_csv(tmp_path / "t.csv", families=True, texture=True))
    assert table.has_family_column and table.has_texture
    assert table.family_names == ["kitti2015", "middlebury2001-tsukuba", "middlebury2001-venus", "motorcycle"]
    assert fold_labels(table)[1] == "family"
    six = table.matrix(TEXTURE)
    assert six.dtype == np.int64 and six.shape == (len(table.names), 6) and np.array_equal(six[:, 4:], table.texture)
    part = table.subset(np.arange(10))
    assert part.has_family_column and np.array_equal(part.texture, table.texture[:10])
    assert np.array_equal(part.families, table.families[:10])


def test_family_splits_never_put_one_family_on_both_sides() -> None:
    rng = np.random.default_rng(1)
    table = family_table(rng, 6, 3, 6, lambda f, t: t[0] > 200_000)
    labels, kind = fold_labels(table)
    assert kind == "family"
    for train, test in splits_by(labels):
        assert not set(table.families[train].tolist()) & set(table.families[test].tolist())
        assert len(set(table.families[test].tolist())) == 1


def test_held_out_families_keep_every_sibling_out_of_training(monkeypatch: pytest.MonkeyPatch) -> None:
    """Each family's label is a coin flip of its own: a leak through a sibling scene would score far above chance.
    Every search, inner folds included, sees only the training families."""
    rng = np.random.default_rng(2)
    coins = rng.permutation([0, 1] * 8)  # balanced, so no majority vote can pass for a rule
    table = family_table(rng, 16, 2, 4, lambda f, t: coins[f])
    seen: list[tuple[set[str], set[str]]] = []
    choose = held_out_module.choose_selection

    def recording_choose(train: Table, features: tuple = PAPER, space: dict | None = None, cut: bool = True) -> tuple[dict, float]:
        seen.append((set(train.families.tolist()), set(train.scenes.tolist())))
        for inner_train, inner_test in splits_by(fold_labels(train)[0]):
            assert not set(train.families[inner_train].tolist()) & set(train.families[inner_test].tolist())
        return choose(train, features, space, cut)

    monkeypatch.setattr(held_out_module, "choose_selection", recording_choose)
    plans = {"paper": SetPlan(PAPER, ("mae",)), "texture": SetPlan(TEXTURE)}
    got = held_out_predictions(table, "family", plans, workers=1)
    folds = [c["held_out"] for c in got.chosen]
    assert folds == table.family_names and len(seen) == 2 * len(folds)
    for index, family in enumerate(folds):
        scenes = {s for s in table.scene_names if s.startswith(family)}
        assert got.chosen[index]["scenes"] == sorted(scenes)
        for families, train_scenes in seen[2 * index : 2 * index + 2]:
            assert family not in families and not scenes & train_scenes
    accuracy = (got.predstereo_label == table.label).mean()
    assert accuracy < 0.75, f"held-out accuracy {accuracy:.2f} on coin-flip families: something leaks"


def test_the_texture_set_learns_a_rule_the_paper_set_cannot_see() -> None:
    rng = np.random.default_rng(3)
    table = family_table(rng, 6, 2, 12, lambda f, t: t[0] > t[1])
    plans = {"paper": SetPlan(PAPER, ("mae",)), "texture": SetPlan(TEXTURE, ("mae",))}
    got = held_out_predictions(table, "family", plans, workers=1)
    assert (got.sets["texture"].label == table.label).mean() > 0.8
    assert (got.sets["paper"].label == table.label).mean() < 0.7


def test_learning_curve_shape_on_a_small_fixture() -> None:
    rng = np.random.default_rng(4)
    table = family_table(rng, 9, 1, 12, lambda f, t: t[0] > 150_000)
    assert curve_sizes(9) == [2, 4, 8] and curve_sizes(38) == [2, 4, 8, 16, 32, 37] and curve_sizes(3) == [2]
    names = table.family_names
    for size in (2, 8):
        draws = draw_families(names, size, 5)
        assert len(draws) == 5 and all(len(d) == size and set(d) <= set(names) for d in draws)
    held = [set(names) - set(d) for d in draw_families(names, 8, 5)]
    assert len({frozenset(h) for h in held}) == 5  # all-but-one draws hold out five different families
    curve = learning_curve(table, {"paper": PAPER, "texture": TEXTURE}, draws=5, workers=1)
    assert curve["sizes"] == [2, 4, 8] and curve["draws"] == 5 and curve["families"] == 9
    for name in ("paper", "texture"):
        points = curve["sets"][name]
        assert [p["families"] for p in points] == [2, 4, 8]
        for p in points:
            assert p["draws"] == 5 and len(p["errors"]) == 5 and p["error_std"] >= 0
            assert p["gain_mean"] == pytest.approx(p["cnn_mean"] - p["error_mean"])
    assert curve["sets"]["texture"][-1]["error_mean"] < curve["sets"]["paper"][-1]["error_mean"]


def test_low_conf_objective_makes_the_flag_fire_where_mae_keeps_it_silent() -> None:
    """A fifth of the frames are below 50 and T_R tells which: the MAE tree may smear them, the low_conf tree flags them."""
    rng = np.random.default_rng(5)
    table = family_table(rng, 6, 2, 10, lambda f, t: 0)
    low = table.texture[:, 1] > 320_000
    err = np.where(low, rng.uniform(52, 60, len(low)), rng.uniform(5, 45, len(low)))
    table = Table(table.names, table.groups, table.scenes, table.x, table.x_all, err, err + 1, np.zeros(len(err), np.int64),
                  100 - err, "synthetic", table.families, table.texture, True)
    sel = {"max_depth": 1, "weighting": "none"}
    params, score = choose_confidence(table, TEXTURE, "low_conf", sel)
    assert "low_weight" in params and score < 0.2
    model = fit_confidence(table, params, TEXTURE)
    predicted = model.predict(np.column_stack([table.matrix(TEXTURE), np.zeros(len(err), np.int64)]))
    flagged = np.floor(predicted + 0.5) < 50
    assert flag_balance(flagged, low) > 0.8
    assert confidence_score(table, np.column_stack([predicted, predicted]), "low_conf", np.zeros(len(err))) < 0.2
    assert flag_balance(np.zeros(5, bool), np.zeros(5, bool)) == 1.0 and flag_balance(np.ones(5, bool), np.zeros(5, bool)) == 0.0


@pytest.mark.parametrize("kind", ["classifier", "regressor"])
def test_a_tree_cut_at_depth_d_is_the_tree_fitted_to_depth_d(kind: str) -> None:
    """With one feature no two features can tie, so the cut tree must be exactly the shallower fit."""
    rng = np.random.default_rng(6)
    x = rng.integers(0, 1 << 20, (300, 1))
    y = (np.sin(x[:, 0] / 50_000) > 0).astype(int) if kind == "classifier" else np.sin(x[:, 0] / 50_000) * 40 + 50
    model = DecisionTreeClassifier if kind == "classifier" else DecisionTreeRegressor
    deep = model(max_depth=5, min_samples_leaf=3, random_state=0).fit(x, y)
    probe = rng.integers(0, 1 << 20, (500, 1))
    for depth in range(1, 6):
        shallow = model(max_depth=depth, min_samples_leaf=3, random_state=0).fit(x, y)
        assert np.array_equal(predict_at_depth(deep, probe, depth), shallow.predict(probe))


def test_cut_search_chooses_as_the_full_search_on_the_committed_table() -> None:
    table = load_table(TABLE)
    table = table.subset(np.flatnonzero(np.isin(table.scenes, table.scene_names[:6])))
    # The same choice; the held-out score may differ in the last digit (the sums run in another order).
    pairs = [(choose_selection(table, PAPER, cut=True), choose_selection(table, PAPER, cut=False)),
             (choose_confidence(table, cut=True), choose_confidence(table, cut=False))]
    for (cut_params, cut_score), (full_params, full_score) in pairs:
        assert cut_params == full_params and cut_score == pytest.approx(full_score, rel=1e-12)
    fit_selection(table, {"max_depth": 2, "weighting": "gap"})


def test_datasets_by_scene_prefix() -> None:
    assert [dataset_of(s) for s in ("kitti2015-000001", "kitti2012-000070", "middlebury2014-piano", "motorcycle",
                                    "eth3d-forest_1s", "somewhere")] == ["KITTI", "KITTI", "Middlebury", "Middlebury", "ETH3D", "other"]


def test_train_six_features_on_a_texture_table(tmp_path: Path) -> None:
    table = small_csv(tmp_path / "t.csv", families=True, texture=True)
    done = predstereo("train", "--table", str(table), "--out", str(tmp_path / "six"), "--features", "texture")
    assert done.returncode == 0, done.stderr
    import json

    manifest = json.loads((tmp_path / "six" / "manifest.json").read_text())
    assert manifest["features"]["selection"] == list(TEXTURE) and manifest["features"]["confidence"] == [*TEXTURE, "label"]
    assert manifest["hyper_parameters"]["chosen_by"].startswith("leave-one-family-out")
    assert "families" in manifest["training_data"] and "TEXTURE=1" in manifest["training_data"]
    read_tree_files(tmp_path / "six")
    done = predstereo("train", "--table", str(table), "--out", str(tmp_path / "low"), "--confidence", "low_conf")
    assert done.returncode == 0, done.stderr
    manifest = json.loads((tmp_path / "low" / "manifest.json").read_text())
    assert manifest["hyper_parameters"]["confidence_objective"] == "low_conf" and "low_weight" in manifest["hyper_parameters"]["confidence"]
