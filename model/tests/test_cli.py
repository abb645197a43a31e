# SPDX-License-Identifier: Apache-2.0
"""The command line as a user meets it: results, and one clear line for every bad input."""

from __future__ import annotations

import json
from pathlib import Path

import cv2
import numpy as np
import pytest
from cli_run import predstereo
from predstereo.builds import reader_first_beat, reader_issue_ahead
from predstereo.features import pair_features
from predstereo.imageio import load_rgb
from predstereo.paths import TEXTURE_INIT_DIR
from predstereo.reference import float_features


def write_rgb(path: Path, rgb: np.ndarray) -> Path:
    assert cv2.imwrite(str(path), rgb[..., ::-1].copy() if rgb.ndim == 3 and rgb.shape[2] == 3 else rgb)
    return path


@pytest.fixture
def pair(tmp_path: Path) -> tuple[Path, Path, np.ndarray, np.ndarray]:
    rng = np.random.default_rng(3)
    left = rng.integers(0, 256, (30, 41, 3), dtype=np.uint8)
    right = rng.integers(0, 40, (30, 41, 3), dtype=np.uint8)
    return write_rgb(tmp_path / "l.png", left), write_rgb(tmp_path / "r.png", right), left, right


def test_features_json_has_exactly_the_spec_keys(pair: tuple) -> None:
    left_path, right_path, left, right = pair
    done = predstereo("features", "--left", str(left_path), "--right", str(right_path), "--json")
    assert done.returncode == 0, done.stderr
    got = json.loads(done.stdout)
    assert list(got) == ["B_L", "K_L", "B_R", "K_R", "N"]
    f = pair_features(left, right)
    assert got == {"B_L": f.B_L, "K_L": f.K_L, "B_R": f.B_R, "K_R": f.K_R, "N": f.N}


def test_features_text_shows_float_values(pair: tuple) -> None:
    left_path, right_path, left, _ = pair
    done = predstereo("features", "--left", str(left_path), "--right", str(right_path))
    assert done.returncode == 0
    assert f"{float_features(left).brightness:.3f}" in done.stdout and "N = 1230 pixels" in done.stdout


@pytest.mark.parametrize("suffix", [".png", ".jpg", ".ppm"])
def test_loads_png_jpeg_ppm_as_rgb(tmp_path: Path, suffix: str) -> None:
    rgb = np.zeros((8, 8, 3), np.uint8)
    rgb[..., 0] = 200  # pure red: survives JPEG well enough to tell R from B
    image = load_rgb(write_rgb(tmp_path / f"red{suffix}", rgb))
    assert image.shape == (8, 8, 3) and image[..., 0].min() > 180 and image[..., 2].max() < 30


def bad_inputs(tmp_path: Path) -> dict[str, tuple[Path, Path, str]]:
    good = write_rgb(tmp_path / "good.png", np.zeros((4, 4, 3), np.uint8))
    other = write_rgb(tmp_path / "other.png", np.zeros((4, 5, 3), np.uint8))
    gray = write_rgb(tmp_path / "gray.png", np.zeros((4, 4), np.uint8))
    deep = write_rgb(tmp_path / "deep.png", np.zeros((4, 4, 3), np.uint16))
    alpha = tmp_path / "alpha.png"
    cv2.imwrite(str(alpha), np.zeros((4, 4, 4), np.uint8))
    text = tmp_path / "text.png"
    text.write_text("not an image")
    empty = tmp_path / "empty.png"
    empty.write_bytes(b"")
    huge = write_rgb(tmp_path / "huge.png", np.zeros((4097, 4096, 3), np.uint8))
    return {
        "missing": (tmp_path / "nope.png", good, "no such file"),
        "unreadable": (text, good, "not a readable image"),
        "empty": (empty, good, "empty"),
        "grayscale": (gray, good, "grayscale"),
        "16-bit": (deep, good, "uint16"),
        "alpha": (alpha, good, "alpha"),
        "sizes": (good, other, "one size"),
        "too many pixels": (huge, huge, "2^24-1"),
    }


def test_bad_input_gets_one_line_and_exit_2(tmp_path: Path) -> None:
    for name, (left, right, words) in bad_inputs(tmp_path).items():
        done = predstereo("features", "--left", str(left), "--right", str(right))
        assert done.returncode == 2, name
        lines = done.stderr.strip().splitlines()
        assert len(lines) == 1 and "Traceback" not in done.stderr, f"{name}: {done.stderr}"
        assert words in lines[0], f"{name}: {lines[0]}"
        assert done.stdout == ""


def test_only_one_of_left_and_right(tmp_path: Path) -> None:
    good = write_rgb(tmp_path / "good.png", np.zeros((4, 4, 3), np.uint8))
    done = predstereo("sim", "--left", str(good))
    assert done.returncode == 2 and "both --left and --right" in done.stderr


@pytest.mark.parametrize("sim", ["icarus", "verilator"])
def test_sim_matches_the_model(pair: tuple, sim: str) -> None:
    left_path, right_path, left, right = pair
    done = predstereo("sim", "--left", str(left_path), "--right", str(right_path), "--sim", sim, "--json")
    assert done.returncode == 0, done.stderr[-2000:]
    report = json.loads(done.stdout)
    assert {"features", "label", "confidence", "low_conf", "cycles", "latency", "match"} <= set(report)
    assert report["match"] is True and report["results_out"] == 1
    f = pair_features(left, right)
    assert report["features"] == list(f.vector())
    beats = -(-30 * 41 // 21)
    assert 0 < report["latency"] <= 512 and report["cycles"] == beats + report["latency"]


def test_sim_texture_build_shows_t_beside_the_model(pair: tuple) -> None:
    """--texture (make sim TEXTURE=1): a TEXTURE = 1 build with the shipped six-feature trees; T_L and T_R from
    FEATURE5 and FEATURE6 equal the golden model's, CAPS reads 1, and the result is the six-feature tree's."""
    left_path, right_path, left, right = pair
    done = predstereo("sim", "--left", str(left_path), "--right", str(right_path), "--texture", "--json")
    assert done.returncode == 0, done.stderr[-2000:]
    report = json.loads(done.stdout)
    assert report["match"] is True and report["caps"] == 1
    assert report["texture"] == list(pair_features(left, right).texture())
    assert 0 < report["latency"] <= 640


def test_sim_refuses_a_texture_tree_in_a_paper_build(pair: tuple) -> None:
    """A tree that tests T_L or T_R is not loaded into a TEXTURE = 0 build, which reads CAPS as 0: one line, exit 2."""
    left_path, right_path, _, _ = pair
    done = predstereo("sim", "--left", str(left_path), "--right", str(right_path), "--tree", str(TEXTURE_INIT_DIR))
    assert done.returncode == 2 and "Traceback" not in done.stderr, done.stderr[-2000:]
    assert "CAPS bit 0 is 0" in done.stderr and done.stdout == ""


@pytest.mark.parametrize(("sim", "latency"), [("verilator", 2), pytest.param("icarus", 1, marks=pytest.mark.slow)])
def test_sim_through_the_sram_front_end(pair: tuple, sim: str, latency: int) -> None:
    """--front sram: the same result as the stream, read through predstereo_sram_top's SRAM; the frame's
    clocks from the start are the stream's from the first beat plus the reader's start to first beat."""
    left_path, right_path, left, right = pair
    done = predstereo("sim", "--left", str(left_path), "--right", str(right_path), "--sim", sim, "--front", "sram",
                      "--read-latency", str(latency), "--json")
    assert done.returncode == 0, done.stderr[-2000:]
    report = json.loads(done.stdout)
    assert report["match"] is True and report["results_out"] == 1 and report["front"] == "sram"
    assert report["features"] == list(pair_features(left, right).vector())
    assert report["start_to_result"] == report["cycles"] + reader_first_beat(latency, reader_issue_ahead("SPEED"))


def test_predict_uses_the_tree(pair: tuple, tmp_path: Path) -> None:
    from predstereo.paths import INIT_DIR
    from predstereo.predictor import predict
    from predstereo.treefiles import read_tree_files

    left_path, right_path, left, right = pair
    done = predstereo("predict", "--left", str(left_path), "--right", str(right_path), "--json")
    assert done.returncode == 0, done.stderr
    got = json.loads(done.stdout)
    want = predict(read_tree_files(INIT_DIR), pair_features(left, right).vector())
    assert got["label"] == int(want.label[0]) and got["confidence"] == int(want.confidence[0])
    assert got["low_conf"] == bool(want.low_conf[0])
    bad = predstereo("predict", "--left", str(left_path), "--right", str(right_path), "--tree", str(tmp_path))
    assert bad.returncode == 2 and "sel_nodes.mem" in bad.stderr and len(bad.stderr.strip().splitlines()) == 1


def test_export_cli(tmp_path: Path) -> None:
    import joblib
    from sklearn.tree import DecisionTreeClassifier, DecisionTreeRegressor

    rng = np.random.default_rng(4)
    x = rng.integers(0, 1 << 20, (200, 4))
    y = (x[:, 0] > x[:, 2]).astype(int)
    joblib.dump(DecisionTreeClassifier(max_depth=4).fit(x, y), tmp_path / "sel.joblib")
    joblib.dump(DecisionTreeRegressor(max_depth=4).fit(np.column_stack([x, y]), rng.uniform(0, 100, 200)), tmp_path / "conf.joblib")
    joblib.dump(DecisionTreeClassifier(max_depth=7).fit(x, y), tmp_path / "deep.joblib")
    (tmp_path / "junk.joblib").write_text("junk")
    out = tmp_path / "tree"
    done = predstereo("export", "--selection", str(tmp_path / "sel.joblib"), "--confidence", str(tmp_path / "conf.joblib"),
                      "--out", str(out), "--description", "unit test")
    assert done.returncode == 0, done.stderr
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["training_data"] == "unit test" and set(manifest["sha256"]) == {
        "sel_nodes.mem", "sel_leaves.mem", "conf_nodes.mem", "conf_leaves.mem"}
    six_x = np.column_stack([x, x[:, :2]])
    joblib.dump(DecisionTreeClassifier(max_depth=4).fit(six_x, y), tmp_path / "six.joblib")
    joblib.dump(DecisionTreeRegressor(max_depth=4).fit(np.column_stack([six_x, y]), rng.uniform(0, 100, 200)), tmp_path / "conf7.joblib")
    six = predstereo("export", "--selection", str(tmp_path / "six.joblib"), "--confidence", str(tmp_path / "conf7.joblib"),
                     "--out", str(tmp_path / "six"), "--features", "B_L,K_L,B_R,K_R,T_L,T_R")
    assert six.returncode == 0, six.stderr
    assert json.loads((tmp_path / "six" / "manifest.json").read_text())["features"] == {
        "selection": ["B_L", "K_L", "B_R", "K_R", "T_L", "T_R"], "confidence": ["B_L", "K_L", "B_R", "K_R", "T_L", "T_R", "label"]}
    for names, conf, words in (("B_L,K_L,B_R,K_R,T_L,ssim", "conf7.joblib", "unknown feature 'ssim'"),
                               ("B_L,K_L,B_R,K_R,T_L,T_R", "conf.joblib", "trained on 5 features, but 7 are named")):
        wrong = predstereo("export", "--selection", str(tmp_path / "six.joblib"), "--confidence", str(tmp_path / conf),
                           "--out", str(tmp_path / "x"), "--features", names)
        assert wrong.returncode == 2 and words in wrong.stderr and "Traceback" not in wrong.stderr, wrong.stderr
    for bad, words in (("deep.joblib", "deep"), ("junk.joblib", "cannot load"), ("nope.joblib", "no such file")):
        done = predstereo("export", "--selection", str(tmp_path / bad), "--confidence", str(tmp_path / "conf.joblib"), "--out", str(out))
        assert done.returncode == 2 and words in done.stderr and "Traceback" not in done.stderr, done.stderr


def test_features_and_predict_print_the_texture_only_when_asked(pair: tuple) -> None:
    left_path, right_path, left, right = pair
    f = pair_features(left, right)
    done = predstereo("features", "--left", str(left_path), "--right", str(right_path), "--json", "--texture")
    assert done.returncode == 0, done.stderr
    got = json.loads(done.stdout)
    assert list(got) == ["B_L", "K_L", "B_R", "K_R", "N", "T_L", "T_R"] and (got["T_L"], got["T_R"]) == f.texture()
    text = predstereo("features", "--left", str(left_path), "--right", str(right_path), "--texture")
    assert f"T_L = {f.T_L} " in text.stdout and f"T_R = {f.T_R} " in text.stdout
    plain = predstereo("features", "--left", str(left_path), "--right", str(right_path))
    assert "T_L" not in plain.stdout
    done = predstereo("predict", "--left", str(left_path), "--right", str(right_path), "--json", "--texture")
    assert done.returncode == 0, done.stderr
    assert list(json.loads(done.stdout)["features"]) == ["B_L", "K_L", "B_R", "K_R", "T_L", "T_R"]
    plain = predstereo("predict", "--left", str(left_path), "--right", str(right_path), "--json")
    assert list(json.loads(plain.stdout)["features"]) == ["B_L", "K_L", "B_R", "K_R"] and "T_L" not in plain.stdout
    text = predstereo("predict", "--left", str(left_path), "--right", str(right_path), "--texture")
    assert f"T_L={f.T_L}  T_R={f.T_R}  N={f.N}" in text.stdout


def test_predict_scores_a_six_feature_tree_as_a_texture_build(pair: tuple, tmp_path: Path) -> None:
    """A stump on T_L: the pair's texture decides, so predict must feed T into slot 5."""
    from predstereo.export import export_trees
    from sklearn.tree import DecisionTreeClassifier, DecisionTreeRegressor

    left_path, right_path, left, right = pair
    f = pair_features(left, right)
    names = ("B_L", "K_L", "B_R", "K_R", "T_L", "T_R")
    x = np.zeros((40, 6), np.int64)
    x[:, 4] = np.arange(40) * (2 * f.T_L // 40 + 1)  # half the rows below the pair's T_L, half above
    y = (x[:, 4] > f.T_L // 2).astype(int)
    sel = DecisionTreeClassifier(max_depth=1).fit(x, y)
    conf = DecisionTreeRegressor(max_depth=1).fit(np.column_stack([x, y]), 30.0 + 40 * y)
    export_trees(sel, conf, tmp_path / "six", "unit test", features=names)
    done = predstereo("predict", "--left", str(left_path), "--right", str(right_path), "--tree", str(tmp_path / "six"), "--json")
    assert done.returncode == 0, done.stderr
    got = json.loads(done.stdout)
    want = int(sel.predict(np.array([[*f.vector(), *f.texture()]]))[0])
    assert got["label"] == want == 1 and got["confidence"] == 70


def test_train_with_texture_on_a_table_without_it_fails_in_one_line(tmp_path: Path) -> None:
    import csv

    from predstereo.paths import REPO_ROOT

    with open(REPO_ROOT / "data" / "default.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    old_table = tmp_path / "old.csv"  # a table from before the texture columns
    with open(old_table, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=[c for c in rows[0] if c not in ("T_L", "T_R")], extrasaction="ignore",
                                lineterminator="\n")
        writer.writeheader()
        writer.writerows(rows)
    done = predstereo("train", "--table", str(old_table), "--out", str(tmp_path / "t"), "--features", "texture")
    assert done.returncode == 2 and "Traceback" not in done.stderr and len(done.stderr.strip().splitlines()) == 1
    assert "T_L" in done.stderr and "make dataset" in done.stderr
    assert not (tmp_path / "t").exists()
