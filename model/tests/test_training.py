"""Training reproduces the shipped trees; the experiments produce the paper's tables from the committed data."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from cli_run import predstereo
from predstereo.paths import INIT_DIR, REPO_ROOT
from predstereo.training.evaluate import BASELINE_M, FOCAL_PX, SCHEMES, safety_buffer
from predstereo.training.table import load_table
from predstereo.training.train import train
from predstereo.treefiles import FILES, MANIFEST

TABLE = REPO_ROOT / "data" / "default.csv"



def test_committed_table_is_large_enough() -> None:
    table = load_table(TABLE)
    assert len(table.names) >= 200
    assert set(table.group_names) == {"clean", "cloud", "rain", "fog", "snow", "frost", "dropout", "night"}
    assert np.array_equal(table.label, (table.err_b < table.err_a).astype(int))
    assert np.allclose(table.confidence, 100 - np.minimum(table.err_a, table.err_b), atol=1e-3)


def test_make_train_reproduces_the_shipped_trees_byte_for_byte(tmp_path: Path) -> None:
    manifest = train(TABLE, tmp_path)
    for name in (*FILES, MANIFEST):
        assert (tmp_path / name).read_bytes() == (INIT_DIR / name).read_bytes(), f"{name} differs from rtl/init"
    assert manifest["hyper_parameters"]["chosen_by"].startswith("leave-one-group-out")


@pytest.fixture(scope="module")
def report(tmp_path_factory: pytest.TempPathFactory) -> tuple[dict, Path]:
    from predstereo.training.reports import write_reports

    out = tmp_path_factory.mktemp("reports")
    return write_reports(TABLE, out), out


def test_evaluation_json_has_the_paper_tables(report: tuple[dict, Path]) -> None:
    result, out = report
    on_disk = json.loads((out / "evaluation.json").read_text())
    assert on_disk["table6"]["predstereo"]["mean"] == pytest.approx(result["table6"]["predstereo"]["mean"])
    assert set(result["table3"]) == {"MLP", "SVM", "KNN", "LR", "AdaBoost", "DT"}
    assert set(result["table6"]) == set(SCHEMES)
    table = load_table(TABLE)
    for group in table.group_names:
        mask = table.groups == group
        assert result["table6"]["cnn"][group] == pytest.approx(table.err_a[mask].mean())
        assert result["table6"]["sgm"][group] == pytest.approx(table.err_b[mask].mean())
        perfect = result["table6"]["perfect"][group]
        assert perfect == pytest.approx(np.minimum(table.err_a, table.err_b)[mask].mean())
        assert all(result["table6"][s][group] >= perfect - 1e-9 for s in SCHEMES)
    for key in ("selection_accuracy", "crucial_accuracy", "confidence_mae"):
        assert isinstance(result[key], float)
    for name in ("evaluation.md", "table3.png", "table6.png", "safety_buffer.png", "feature_use.png", "selection_tree.png"):
        assert (out / name).stat().st_size > 1000, name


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
    assert done.returncode == 2 and "at least two groups" in done.stderr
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
