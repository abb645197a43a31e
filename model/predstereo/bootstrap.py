"""A stop-gap tree pair for `rtl/init/`, trained on the embedded default data.

Until the labelled dataset (real CNN and SGM) exists, the shipped trees
choose between two OpenCV matchers on crops of the motorcycle pair under
simple photometric changes: A = StereoSGBM with a wide window, standing in
for the CNN, B = StereoSGBM with a narrow window. Labels come from the KITTI 3-pixel error against the pair's
ground truth. It exercises the whole path from samples to registers; it is
not the paper's predictor, and the manifest says so.
"""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
from sklearn.tree import DecisionTreeClassifier, DecisionTreeRegressor

from .defaults import DEFAULT_PAIR_NAME
from .export import export_trees
from .features import pair_features

CROP = (200, 280)
MAX_DISPARITY = 64


def three_pixel_error(disparity: np.ndarray, truth: np.ndarray) -> float:
    """Percent of ground-truth pixels off by more than 3 px and 5 %; missing predictions count as wrong."""
    valid = np.isfinite(truth) & (truth > 0)
    wrong = (np.abs(disparity - truth) > 3) & (np.abs(disparity - truth) > 0.05 * truth)
    wrong |= disparity <= 0
    return float(100.0 * np.count_nonzero(wrong & valid) / max(1, np.count_nonzero(valid)))


def sgbm(left: np.ndarray, right: np.ndarray, block: int) -> np.ndarray:
    matcher = cv2.StereoSGBM_create(0, MAX_DISPARITY, block, P1=8 * 3 * block**2, P2=32 * 3 * block**2,
                                    uniquenessRatio=10, mode=cv2.STEREO_SGBM_MODE_SGBM_3WAY)
    return matcher.compute(left, right).astype(np.float32) / 16


def matchers(left: np.ndarray, right: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Slot A: a wide 15x15 window, robust but blurred; slot B: a 3x3 window, sharp but fragile."""
    return sgbm(left, right, 15), sgbm(left, right, 3)


def photometric(image: np.ndarray, kind: str, strength: float, rng: np.random.Generator) -> np.ndarray:
    x = image.astype(np.float32)
    if kind == "night":
        x = 255 * (x / 255) ** (1 + 3 * strength) * (1 - 0.8 * strength)
    elif kind == "fog":
        x = x * (1 - 0.7 * strength) + 230 * 0.7 * strength
    elif kind == "noise":
        x = x + rng.normal(0, 40 * strength, x.shape)
    elif kind == "bright":
        x = x * (1 + strength)
    return np.clip(x, 0, 255).astype(np.uint8)


def samples(left: np.ndarray, right: np.ndarray, truth: np.ndarray, count: int, seed: int) -> list[dict]:
    rng = np.random.default_rng(seed)
    kinds = ("clean", "night", "fog", "noise", "bright")
    rows = []
    for index in range(count):
        y = int(rng.integers(0, left.shape[0] - CROP[0]))
        x = int(rng.integers(MAX_DISPARITY, left.shape[1] - CROP[1]))
        kind = kinds[index % len(kinds)]
        strength = float(rng.uniform(0.2, 1.0))
        window = (slice(y, y + CROP[0]), slice(x - MAX_DISPARITY, x + CROP[1]))
        noise_seed = int(rng.integers(1 << 31))
        pair = [photometric(im[window], kind, strength, np.random.default_rng(noise_seed)) for im in (left, right)]
        bm, sgbm = matchers(*pair)
        gt = truth[window]
        keep = (slice(None), slice(MAX_DISPARITY, None))  # columns every disparity can see
        err_a, err_b = three_pixel_error(bm[keep], gt[keep]), three_pixel_error(sgbm[keep], gt[keep])
        feats = pair_features(pair[0][keep], pair[1][keep])
        rows.append({"features": feats.vector(), "err_a": err_a, "err_b": err_b, "kind": kind})
    return rows


def build(out: Path, count: int = 150, seed: int = 0) -> dict:
    from skimage import data

    left, right, truth = data.stereo_motorcycle()
    rows = samples(left, right, truth, count, seed)
    x = np.array([r["features"] for r in rows], np.int64)
    err = np.array([[r["err_a"], r["err_b"]] for r in rows])
    label = (err[:, 1] < err[:, 0]).astype(np.int64)
    target = 100 - err.min(axis=1)
    sel = DecisionTreeClassifier(max_depth=5, min_samples_leaf=2, class_weight="balanced", random_state=seed).fit(x, label)
    conf = DecisionTreeRegressor(max_depth=5, min_samples_leaf=3, random_state=seed).fit(np.column_stack([x, label]), target)
    description = (
        f"BOOTSTRAP placeholder: {count} crops {CROP[1]}x{CROP[0]} of the {DEFAULT_PAIR_NAME} pair under "
        "clean/night/fog/noise/bright changes; labels from the 3-pixel error of OpenCV StereoSGBM 3-way with a 15x15 "
        "window (slot A, standing in for the CNN) and with a 3x3 window (slot B). "
        "Replaced by the trained predictor of the dataset milestone."
    )
    stats = {
        "samples": count,
        "wins_b": int(label.sum()),
        "train_accuracy": float(sel.score(x, label)),
        "confidence_mae": float(np.mean(np.abs(conf.predict(np.column_stack([x, label])) - target))),
    }
    export_trees(sel, conf, out, description, classes=("A: SGBM 15x15 (CNN slot)", "B: SGBM 3x3 (SGM slot)"),
                 extra={"bootstrap": stats, "seed": seed})
    return stats
