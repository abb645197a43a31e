# SPDX-License-Identifier: Apache-2.0
"""Training reproduces the shipped trees; the experiments produce the paper's tables from the committed data,
on held-out scene families, with nothing of a test family in its training folds."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from cli_run import predstereo
from predstereo.paths import INIT_DIR, REPO_ROOT
from predstereo.training import held_out as held_out_module
from predstereo.training.evaluate import BASELINE_M, FOCAL_PX, SCHEMES, held_out_predictions, safety_buffer
from predstereo.training.fit import fit_selection
from predstereo.training.table import Table, load_table
from predstereo.training.train import train
from predstereo.treefiles import FILES, MANIFEST

TABLE = REPO_ROOT / "data" / "default.csv"



def test_committed_table_is_large_enough() -> None:
    table = load_table(TABLE)
    assert len(table.names) >= 1000
    assert set(table.group_names) == {"clean", "cloud", "rain", "fog", "snow", "frost", "dropout", "night"}
    assert len(table.scene_names) == 69 and "motorcycle" in table.scene_names
    assert len(set(table.families.tolist())) == 38, "every shipped scene family"
    for scene in table.scene_names:
        assert set(table.groups[table.scenes == scene].tolist()) == set(table.group_names), f"{scene} lacks a group"
    assert np.array_equal(table.label, (table.err_b < table.err_a).astype(int))
    assert np.allclose(table.confidence, 100 - np.minimum(table.err_a, table.err_b), atol=1e-3)


def test_make_train_reproduces_the_shipped_trees_byte_for_byte(tmp_path: Path) -> None:
    manifest = train(TABLE, tmp_path)
    for name in (*FILES, MANIFEST):
        assert (tmp_path / name).read_bytes() == (INIT_DIR / name).read_bytes(), f"{name} differs from rtl/init"
    assert manifest["hyper_parameters"]["chosen_by"].startswith("leave-one-family-out")


def test_train_on_the_freely_usable_scenes_alone(tmp_path: Path) -> None:
    """`make train SCENES=free`: trees that never saw a KITTI (non-commercial) frame."""
    from predstereo.dataset.licences import free_scenes

    free = free_scenes()
    assert "motorcycle" in free and not any(name.startswith("kitti") for name in free)
    table = load_table(TABLE)
    samples = int(np.isin(table.scenes, sorted(free)).sum())
    scenes = len(free & set(table.scene_names))
    manifest = train(TABLE, tmp_path, scenes="free")
    assert manifest["scenes"] == "free"
    assert manifest["training_data"].startswith(f"default.csv (freely usable scenes only): {samples} samples of {scenes} scenes")
    done = predstereo("train", "--table", str(TABLE))
    assert done.returncode == 2 and "--out" in done.stderr and "Traceback" not in done.stderr


def family_subset(path: Path) -> Path:
    """Every third family of the committed table, KITTI 2015 among them: the quick evaluation's table."""
    lines = TABLE.read_text().splitlines()
    column = lines[0].split(",").index("family")
    families = sorted({line.split(",")[column] for line in lines[1:]})
    keep = set(families[::3]) | {"kitti2015-000000"}
    path.write_text("\n".join([lines[0], *[line for line in lines[1:] if line.split(",")[column] in keep]]) + "\n")
    return path


@pytest.fixture(scope="module")
def report(tmp_path_factory: pytest.TempPathFactory) -> tuple[dict, Path, Path]:
    """make report on a subset of the families (the full table's run is the slow test below)."""
    from predstereo.training.reports import write_reports

    out = tmp_path_factory.mktemp("reports")
    table = family_subset(out / "subset.csv")
    return write_reports(table, out), out, table


@pytest.fixture(scope="module")
def full_report(tmp_path_factory: pytest.TempPathFactory) -> dict:
    from predstereo.training.reports import write_reports

    return write_reports(TABLE, tmp_path_factory.mktemp("full"))


def test_evaluation_json_has_the_paper_tables(report: tuple[dict, Path, Path]) -> None:
    result, out, subset = report
    on_disk = json.loads((out / "evaluation.json").read_text())
    assert on_disk["table6"]["predstereo"]["mean"] == pytest.approx(result["table6"]["predstereo"]["mean"])
    assert set(result["table3"]) == {"MLP", "SVM", "KNN", "LR", "AdaBoost", "DT"}
    assert set(result["table6"]) == set(SCHEMES)
    table = load_table(subset)
    for group in table.group_names:
        mask = table.groups == group
        assert result["table6"]["cnn"][group] == pytest.approx(table.err_a[mask].mean())
        assert result["table6"]["sgm"][group] == pytest.approx(table.err_b[mask].mean())
        perfect = result["table6"]["perfect"][group]
        assert perfect == pytest.approx(np.minimum(table.err_a, table.err_b)[mask].mean())
        assert all(result["table6"][s][group] >= perfect - 1e-9 for s in SCHEMES)
    for key in ("selection_accuracy", "crucial_accuracy", "confidence_mae"):
        assert isinstance(result[key], float)
    assert set(result["table6_unseen_weather"]) == set(SCHEMES)
    assert result["scenes"] == len(table.scene_names)
    assert all("held_out_scenes" in row for row in result["table3"].values())
    assert {"precision", "recall"} <= set(result["low_conf"])
    assert set(result["confidence_mae_per_scheme"]) == set(SCHEMES)
    # The predictor's own label: the per-scheme figure for predstereo is the headline confidence error.
    assert result["confidence_mae_per_scheme"]["predstereo"] == pytest.approx(result["confidence_mae"])
    # The folds are the families: fewer than the scenes, since siblings share one.
    assert result["families"] == table.family_names and len(table.family_names) < len(table.scene_names)
    assert [c["held_out"] for c in result["hyper_parameters"]["held_out_families"]] == table.family_names
    assert "families" in result["protocol"]
    for name in ("evaluation.md", "table3.png", "table6.png", "table6_unseen_weather.png", "confidence.png", "low_conf.png",
                 "safety_buffer.png", "feature_use.png", "selection_tree.png", "learning_curve.png"):
        assert (out / name).stat().st_size > 1000, name


def test_evaluation_json_has_the_new_views(report: tuple[dict, Path, Path]) -> None:
    from predstereo.training.learning_curve import curve_sizes

    result, out, _ = report
    sets = result["feature_sets"]
    assert list(sets) == ["paper", "texture", "predict_all"]
    assert sets["paper"]["features"] == ["B_L", "K_L", "B_R", "K_R"] and sets["texture"]["features"][4:] == ["T_L", "T_R"]
    assert all(s["available"] for s in sets.values())
    for name in ("paper", "texture", "predict_all"):
        s = sets[name]
        assert set(s["table6"]) == {"cnn", "sgm", "cnn_sgm", "random", "perfect", "predictor"}
        better = min(s["table6"]["cnn"]["mean"], s["table6"]["sgm"]["mean"])
        closed = (better - s["table6"]["predictor"]["mean"]) / (better - s["table6"]["perfect"]["mean"])
        assert s["gap_closed"] == pytest.approx(closed) and isinstance(s["selection_accuracy"], float)
    assert sets["paper"]["table6"]["predictor"] == pytest.approx(result["table6"]["predstereo"])
    curve = result["learning_curve"]
    assert curve["sizes"] == curve_sizes(len(result["families"])) and curve["draws"] >= 5 and list(curve["sets"]) == ["paper", "texture"]
    assert all({"error_mean", "error_std", "gain_mean", "gain_std"} <= set(p) for p in curve["sets"]["paper"])
    objectives = result["low_conf_objectives"]["paper"]
    assert list(objectives) == ["mae", "low_conf"] and result["confidence_objective"] == "mae"
    assert objectives["mae"]["precision"] == pytest.approx(result["low_conf"]["precision"])
    assert all({"precision", "recall", "confidence_mae"} <= set(v) for v in objectives.values())
    datasets = result["per_dataset"]
    assert set(datasets) <= {"KITTI", "Middlebury", "ETH3D"} and sum(d["samples"] for d in datasets.values()) == result["samples"]
    assert all(d["cnn_wins"] + d["sgm_wins"] == d["samples"] and set(d["picks_winner"]) == set(sets)
               for d in datasets.values())
    assert set(result["per_family"]) == set(result["families"])
    assert result["cnn_fine_tuning"]["cnn_on_fine_tuned"] is not None
    bound_sets = result["bounds"]["feature_sets"]
    assert set(bound_sets) == set(result["feature_sets"])
    assert {"precision", "recall"} <= set(bound_sets["paper"]["low_conf_depth5_trained_on_test_table"])
    assert bound_sets["predict_all"]["low_conf_depth5_trained_on_test_table"] is None
    # The target closes a share of the gap: between the perfect predictor and the better single algorithm.
    t6 = result["table6"]
    assert t6["perfect"]["mean"] < result["bounds"]["target_mean"] < min(t6["cnn"]["mean"], t6["sgm"]["mean"])
    md = (out / "evaluation.md").read_text()
    for heading in ("Feature sets", "Learning curve", "by confidence objective", "Per source dataset", "Per scene family"):
        assert heading in md


def assert_close(committed: object, fresh: object, where: str) -> None:
    """Equal structure, numbers equal to rounding (JSON keeps every digit, but float sums may differ in the last)."""
    if isinstance(fresh, dict):
        assert isinstance(committed, dict) and set(committed) == set(fresh), where
        for key in fresh:
            assert_close(committed[key], fresh[key], f"{where}.{key}")
    elif isinstance(fresh, list):
        assert isinstance(committed, list) and len(committed) == len(fresh), where
        for i, (a, b) in enumerate(zip(committed, fresh, strict=True)):
            assert_close(a, b, f"{where}[{i}]")
    elif isinstance(fresh, float):
        assert committed == pytest.approx(fresh), where
    else:
        assert committed == fresh, where


@pytest.mark.slow
def test_committed_reports_are_what_make_report_produces(full_report: dict) -> None:
    result = full_report
    committed = json.loads((REPO_ROOT / "reports" / "evaluation.json").read_text())
    for view in ("table6", "table6_unseen_weather"):
        for scheme in SCHEMES:
            assert committed[view][scheme] == pytest.approx(result[view][scheme]), (view, scheme)
    for key in ("selection_accuracy", "crucial_accuracy", "confidence_mae", "samples", "scenes"):
        assert committed[key] == pytest.approx(result[key]), key
    assert committed["low_conf"] == pytest.approx(result["low_conf"])
    for key in ("low_conf_objectives", "learning_curve", "feature_sets", "per_dataset"):
        assert_close(committed[key], result[key], key)


def synthetic_table(rng: np.random.Generator, scenes: int, per_scene: int, label_of: object) -> Table:
    """Frames of `scenes` scenes, near copies of each other within a scene (as crops and weathers of one view are):
    B_L, B_R and K_R are the scene's own values plus a little noise, K_L is drawn afresh for every frame.
    The label is `label_of(scene, row)`; the frame's gap between the two algorithms is random."""
    names, groups, scene_col, x, err_a, err_b = [], [], [], [], [], []
    group_names = ("clean", "fog", "night")
    for s in range(scenes):
        fingerprint = rng.integers(0, 100_000, 4)
        for k in range(per_scene):
            row = fingerprint + rng.integers(0, 50, 4)
            row[1] = rng.integers(0, 1000)
            label = int(label_of(s, row))  # type: ignore[operator]
            gap = rng.uniform(1, 20)
            names.append(f"s{s}_{k}")
            groups.append(group_names[k % 3])
            scene_col.append(f"scene{s:02d}")
            x.append(row)
            err_a.append(10 + gap * label)
            err_b.append(10 + gap * (1 - label))
    x_arr = np.array(x, np.int64)
    err_a_arr, err_b_arr = np.array(err_a), np.array(err_b)
    label_arr = (err_b_arr < err_a_arr).astype(np.int64)
    # PredictAll sees the same four features (and nine constant columns in place of the float ones).
    x_all = np.column_stack([x_arr, np.zeros((len(names), 9))]).astype(float)
    return Table(names, np.array(groups), np.array(scene_col), x_arr, x_all, err_a_arr, err_b_arr, label_arr,
                 100 - np.minimum(err_a_arr, err_b_arr), "synthetic")


def test_held_out_scenes_leave_nothing_of_the_test_scene_in_training(monkeypatch: pytest.MonkeyPatch) -> None:
    """Each scene's label is a coin flip of its own, so a leak would score far above chance and an honest
    protocol cannot; and every hyper-parameter search sees only the training scenes."""
    rng = np.random.default_rng(7)
    coins = rng.integers(0, 2, 12)
    table = synthetic_table(rng, 12, 6, lambda s, row: coins[s])
    seen: list[set[str]] = []
    choose = held_out_module.choose_selection

    def recording_choose(train: Table, features: tuple = ("B_L", "K_L", "B_R", "K_R"), space: dict | None = None,
                         cut: bool = True) -> tuple[dict, float]:
        seen.append(set(train.scenes.tolist()))
        return choose(train, features, space, cut)

    monkeypatch.setattr(held_out_module, "choose_selection", recording_choose)
    held_out = held_out_predictions(table, "scene", workers=1)  # in this process, where the recorder is
    fold_scenes = [c["held_out"] for c in held_out.chosen]
    assert fold_scenes == table.scene_names
    assert len(seen) == 2 * len(fold_scenes)  # PredStereo's and PredictAll's search in every fold
    for index, scene in enumerate(fold_scenes):
        assert scene not in seen[2 * index] and scene not in seen[2 * index + 1]
    in_sample = fit_selection(table, {"max_depth": 5, "weighting": "none"}).predict(table.x)
    assert (in_sample == table.label).mean() == 1.0  # the features do tell scenes apart
    accuracy = (held_out.predstereo_label == table.label).mean()
    assert accuracy < 0.75, f"held-out accuracy {accuracy:.2f} on coin-flip scenes: something leaks"


def test_held_out_scenes_find_a_rule_shared_by_the_scenes() -> None:
    rng = np.random.default_rng(8)
    table = synthetic_table(rng, 5, 24, lambda s, row: row[1] > 500)
    held_out = held_out_predictions(table, "scene")
    assert (held_out.predstereo_label == table.label).mean() > 0.85


def test_gap_weights_win_the_frames_that_matter() -> None:
    """Many frames where A wins by a hair, a few where B wins by far, and no feature to tell them apart:
    counting frames picks A, weighting by the gap picks B, and B is the lower mean error."""
    n_small, n_large = 40, 10
    x = np.tile(np.array([[100, 5, 100, 5]], np.int64), (n_small + n_large, 1))
    err_a = np.concatenate([np.full(n_small, 10.0), np.full(n_large, 40.0)])
    err_b = np.concatenate([np.full(n_small, 10.5), np.full(n_large, 12.0)])
    label = (err_b < err_a).astype(np.int64)
    n = len(label)
    table = Table([str(i) for i in range(n)], np.array(["clean"] * n), np.array(["s"] * n), x, x.astype(float), err_a, err_b, label,
                  100 - np.minimum(err_a, err_b), "synthetic")
    by_count = fit_selection(table, {"max_depth": 1, "weighting": "none"}).predict(x)
    by_gap = fit_selection(table, {"max_depth": 1, "weighting": "gap"}).predict(x)
    assert set(by_count.tolist()) == {0} and set(by_gap.tolist()) == {1}
    assert table.chosen_error(by_gap).mean() < table.chosen_error(by_count).mean()


def test_safety_buffer_formula_matches_the_papers_example() -> None:
    # The paper: a 1-px error at 50 m is about 6.4 m of depth, 320 ms of buffer at 70 km/h.
    d = BASELINE_M * FOCAL_PX / 50
    depth_error = (BASELINE_M * FOCAL_PX / (d - 1) - BASELINE_M * FOCAL_PX / (d + 1)) / 2
    assert depth_error == pytest.approx(6.4, abs=0.15)
    cut = safety_buffer({"all_wrong": {"mean": 100.0}})["all_wrong"]["50"]
    assert cut == pytest.approx(1000 * (50 - BASELINE_M * FOCAL_PX / (d + 3)) / (70 / 3.6), rel=1e-6)


def test_train_and_evaluate_refuse_bad_tables(tmp_path: Path) -> None:
    done = predstereo("train", "--table", str(tmp_path / "none.csv"), "--out", str(tmp_path / "t"))
    assert done.returncode == 2 and "no such file" in done.stderr and "Traceback" not in done.stderr
    one_group = tmp_path / "one.csv"
    lines = TABLE.read_text().splitlines()
    one_group.write_text("\n".join([lines[0], *[line for line in lines[1:] if ",clean," in line]]) + "\n")
    done = predstereo("evaluate", "--table", str(one_group), "--out", str(tmp_path / "r"))
    assert done.returncode == 2 and "at least two augmentation groups" in done.stderr
    two_scenes = tmp_path / "two.csv"
    header = lines[0].split(",")
    scene = header.index("scene")
    keep = sorted({line.split(",")[scene] for line in lines[1:]})[:2]
    two_scenes.write_text("\n".join([lines[0], *[line for line in lines[1:] if line.split(",")[scene] in keep]]) + "\n")
    done = predstereo("evaluate", "--table", str(two_scenes), "--out", str(tmp_path / "r"))
    assert done.returncode == 2 and "at least three scene families" in done.stderr and "Traceback" not in done.stderr
    broken = tmp_path / "broken.csv"
    broken.write_text("sample,group\nx,clean\n")
    done = predstereo("train", "--table", str(broken), "--out", str(tmp_path / "t"))
    assert done.returncode == 2 and "not a PredStereo dataset table" in done.stderr


def test_run_writes_the_chosen_disparity_and_scores_both(tmp_path: Path) -> None:
    pytest.importorskip("torch", reason="the cnn extra (make cnn) is not installed")
    import cv2
    from predstereo.dataset.disparity_io import write_pfm
    from predstereo.dataset.sources import BasePair, scaled
    from skimage import data

    left, right, truth = data.stereo_motorcycle()
    half = scaled(BasePair("m", left, right, truth.astype(np.float32)), 0.5, "half")
    cv2.imwrite(str(tmp_path / "l.png"), half.left[:, :, ::-1])
    cv2.imwrite(str(tmp_path / "r.png"), half.right[:, :, ::-1])
    write_pfm(tmp_path / "gt.pfm", half.truth)
    out = tmp_path / "out" / "disp.png"
    done = predstereo("run", "--left", str(tmp_path / "l.png"), "--right", str(tmp_path / "r.png"), "--gt", str(tmp_path / "gt.pfm"),
                      "--out", str(out), "--json")
    assert done.returncode == 0, done.stderr[-2000:]
    result = json.loads(done.stdout)
    written = cv2.imread(str(out), cv2.IMREAD_UNCHANGED)
    assert written.dtype == np.uint16 and written.shape == half.left.shape[:2]
    assert (tmp_path / "out" / "disp_preview.png").is_file()
    assert result["choice_right"] == ((result["err_a"] <= result["err_b"]) == (result["label"] == 0))
    assert result["err_a"] < 15  # PSMNet on the half-size pair
    bad = predstereo("run", "--left", str(tmp_path / "l.png"), "--right", str(tmp_path / "r.png"), "--out", str(tmp_path / "x.jpg"))
    assert bad.returncode == 2 and ".png" in bad.stderr


def test_texture_decision_pairs_the_families() -> None:
    """The TEXTURE default's rule: each family's mean error under both sets, paired; the texture wins only when
    its mean gain exceeds the gain's standard error across families."""
    from predstereo.training.comparisons import texture_decision
    from predstereo.training.held_out import Predictions, SetPredictions

    rng = np.random.default_rng(5)
    table = synthetic_table(rng, 6, 4, lambda s, row: s % 2)
    families = table.families
    right, wrong = table.label, 1 - table.label

    def decide(texture_label: np.ndarray) -> dict:
        sets = {name: SetPredictions(label, {}, {}) for name, label in (("paper", wrong), ("texture", texture_label))}
        return texture_decision(table, Predictions(sets, []))

    better = decide(right)
    assert better["texture_better"] and better["families"] == len(set(families.tolist())) and better["families_worse"] == 0
    gaps = np.array([table.gap[families == f].mean() for f in table.family_names])
    assert better["gain"] == pytest.approx(gaps.mean())
    assert better["gain_stderr"] == pytest.approx(gaps.std(ddof=1) / np.sqrt(len(gaps)))
    same = decide(wrong)
    assert not same["texture_better"] and same["gain"] == 0
