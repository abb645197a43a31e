# SPDX-License-Identifier: Apache-2.0
"""Where the stereo pairs with ground truth come from: the shipped scenes, KITTI-layout folders, Middlebury 2014.

The default source is every shipped scene: the motorcycle pair bundled with
scikit-image and the eleven KITTI and Middlebury pairs in `data/scenes/`.
Each scene gives the same two base pairs, scaled to a pixel budget so that
the CNN costs about the same on every one; every base pair records its scene,
so the evaluation can keep a scene's crops, scales and augmentations on one
side of a split.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, replace
from pathlib import Path

import cv2
import numpy as np

from ..errors import InputError
from ..imageio import load_rgb
from ..paths import REPO_ROOT
from .disparity_io import read_kitti_png, read_pfm

SCENES_DIR = REPO_ROOT / "data" / "scenes"
# About 2.5-4 s of PSMNet a sample on 2 cores; the second base pair is the same view at 3/4 of that scale.
PIXEL_BUDGET = 120_000
SECOND_SCALE = 0.75
# Seeds per augmentation group and base pair. Twelve scenes, two base pairs each, 3 seeds: 528 samples.
DEFAULT_SEEDS = {"default": 3}


@dataclass(frozen=True)
class BasePair:
    """One view pair with ground-truth disparity of the left view (inf where unknown)."""

    name: str
    left: np.ndarray
    right: np.ndarray
    truth: np.ndarray
    scene: str = ""


def check_sizes(name: str, left: np.ndarray, right: np.ndarray, truth: np.ndarray, files: tuple[Path, Path, Path]) -> None:
    if left.shape != right.shape:
        raise InputError(f"{files[1]}: {right.shape[1]}x{right.shape[0]}, but {files[0]} is {left.shape[1]}x{left.shape[0]}")
    if truth.shape != left.shape[:2]:
        raise InputError(f"{files[2]}: ground truth {truth.shape[1]}x{truth.shape[0]}, but the images are {left.shape[1]}x{left.shape[0]}")


def scaled(pair: BasePair, scale: float, name: str) -> BasePair:
    """Images resized with area averaging; disparities resized nearest and scaled with the width."""
    h, w = round(pair.left.shape[0] * scale), round(pair.left.shape[1] * scale)
    left, right = (cv2.resize(im, (w, h), interpolation=cv2.INTER_AREA) for im in (pair.left, pair.right))
    truth = cv2.resize(np.where(np.isfinite(pair.truth), pair.truth, 0).astype(np.float32), (w, h), interpolation=cv2.INTER_NEAREST)
    truth = np.where(truth > 0, truth * (w / pair.left.shape[1]), np.inf).astype(np.float32)
    return BasePair(name, left, right, truth, pair.scene)


def cropped(pair: BasePair, top: int, left_col: int, height: int, width: int, name: str) -> BasePair:
    window = (slice(top, top + height), slice(left_col, left_col + width))
    return BasePair(name, pair.left[window].copy(), pair.right[window].copy(), pair.truth[window].copy(), pair.scene)


def budget_bases(scene: BasePair) -> list[BasePair]:
    """Two base pairs of a scene: scaled to the pixel budget (never up), and 3/4 of that."""
    h, w = scene.left.shape[:2]
    first = min(1.0, (PIXEL_BUDGET / (w * h)) ** 0.5)
    out = []
    for scale in (first, first * SECOND_SCALE):
        name = f"{scene.scene}_s{round(100 * scale):03d}"
        out.append(replace(scene, name=name) if scale == 1.0 else scaled(scene, scale, name))
    return out


def motorcycle_scene() -> BasePair:
    """The Middlebury 2014 motorcycle pair bundled with scikit-image (missing ground truth is +inf)."""
    from skimage import data

    left, right, truth = data.stereo_motorcycle()
    return BasePair("motorcycle", np.ascontiguousarray(left), np.ascontiguousarray(right), truth.astype(np.float32), "motorcycle")


def default_bases() -> list[BasePair]:
    """Every shipped scene, two base pairs each: the motorcycle pair, then `data/scenes/` in name order."""
    scenes = [motorcycle_scene(), *kitti_scenes(SCENES_DIR)]
    return [base for scene in scenes for base in budget_bases(scene)]


def kitti_scenes(folder: Path) -> Iterator[BasePair]:
    """Every `training/image_2/NAME_10.png` of a KITTI-2015-layout folder, at full size; NAME is the scene."""
    root = Path(folder) / "training"
    lefts = sorted((root / "image_2").glob("*_10.png"))
    if not lefts:
        raise InputError(f"{folder}: not a KITTI-2015 folder (no training/image_2/*_10.png)")
    for left_path in lefts:
        right_path = root / "image_3" / left_path.name
        truth_path = root / "disp_occ_0" / left_path.name
        for path in (right_path, truth_path):
            if not path.is_file():
                raise InputError(f"{path}: missing (KITTI layout: training/image_2, image_3, disp_occ_0)")
        left, right, truth = load_rgb(left_path), load_rgb(right_path), read_kitti_png(truth_path)
        check_sizes(left_path.stem, left, right, truth, (left_path, right_path, truth_path))
        scene = left_path.stem.removesuffix("_10")
        yield BasePair(scene, left, right, truth, scene)


def kitti_bases(folder: Path) -> Iterator[BasePair]:
    """`kitti:DIR`: every pair of the folder at full size, one base pair and one scene each."""
    for pair in kitti_scenes(folder):
        yield replace(pair, name=f"kitti_{pair.scene}_10")


def middlebury_bases(folder: Path) -> Iterator[BasePair]:
    scenes = sorted(p for p in Path(folder).iterdir() if (p / "im0.png").is_file()) if Path(folder).is_dir() else []
    if not scenes:
        raise InputError(f"{folder}: not a Middlebury 2014 folder (no */im0.png with im1.png and disp0.pfm)")
    for scene in scenes:
        files = (scene / "im0.png", scene / "im1.png", scene / "disp0.pfm")
        for path in files[1:]:
            if not path.is_file():
                raise InputError(f"{path}: missing (Middlebury layout: SCENE/im0.png, im1.png, disp0.pfm)")
        left, right, truth = load_rgb(files[0]), load_rgb(files[1]), read_pfm(files[2])
        check_sizes(scene.name, left, right, truth, files)
        yield BasePair(f"middlebury_{scene.name}", left, right, truth, scene.name)


def bases_for(source: str) -> tuple[list[BasePair], str]:
    """The base pairs of `default`, `kitti:DIR` or `middlebury:DIR`, and a description."""
    if source == "default":
        return default_bases(), "default"
    kind, _, folder = source.partition(":")
    if kind == "kitti" and folder:
        return list(kitti_bases(Path(folder))), source
    if kind == "middlebury" and folder:
        return list(middlebury_bases(Path(folder))), source
    raise InputError(f"--source {source!r}: use default, kitti:DIR or middlebury:DIR")
