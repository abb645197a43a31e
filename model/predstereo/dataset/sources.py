# SPDX-License-Identifier: Apache-2.0
"""Where the stereo pairs with ground truth come from: the shipped scenes, KITTI-layout folders, Middlebury 2014.

The default source is every shipped scene: the motorcycle pair bundled with
scikit-image and the 68 KITTI, Middlebury and ETH3D pairs in `data/scenes/`.
Each scene gives one base pair, scaled to a pixel budget so that the CNN
costs about the same on every one. Every base pair records its scene and its
scene family (pairs of one place or one set of objects: ETH3D's `_l`/`_s`
views of one rig frame, Middlebury's numbered siblings), so the evaluation
can keep a whole family on one side of every split.
"""

from __future__ import annotations

import json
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
# About 3-4.5 s of PSMNet a sample on 2 cores: the default source's 1,035 samples build in
# about 75 minutes from an empty cache (docs/DATASET.md has the measured time).
PIXEL_BUDGET = 80_000
# Seeds per augmentation group and base pair. 69 scenes, one base pair each, 2 seeds of each
# of the 7 weather groups plus the clean pair: 69 x 15 = 1,035 samples.
DEFAULT_SEEDS = {"default": 2}


@dataclass(frozen=True)
class BasePair:
    """One view pair with ground-truth disparity of the left view (inf where unknown)."""

    name: str
    left: np.ndarray
    right: np.ndarray
    truth: np.ndarray
    scene: str = ""
    family: str = ""  # the scene itself where no manifest says otherwise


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
    return replace(pair, name=name, left=left, right=right, truth=truth)


def cropped(pair: BasePair, top: int, left_col: int, height: int, width: int, name: str) -> BasePair:
    window = (slice(top, top + height), slice(left_col, left_col + width))
    return replace(pair, name=name, left=pair.left[window].copy(), right=pair.right[window].copy(), truth=pair.truth[window].copy())


def budget_base(scene: BasePair) -> BasePair:
    """The scene scaled to the pixel budget (never up)."""
    h, w = scene.left.shape[:2]
    scale = min(1.0, (PIXEL_BUDGET / (w * h)) ** 0.5)
    name = f"{scene.scene}_s{round(100 * scale):03d}"
    return replace(scene, name=name) if scale == 1.0 else scaled(scene, scale, name)


def motorcycle_scene() -> BasePair:
    """The Middlebury 2014 motorcycle pair bundled with scikit-image (missing ground truth is +inf)."""
    from skimage import data

    left, right, truth = data.stereo_motorcycle()
    return BasePair("motorcycle", np.ascontiguousarray(left), np.ascontiguousarray(right), truth.astype(np.float32),
                    "motorcycle", "motorcycle")


def default_bases() -> list[BasePair]:
    """Every shipped scene, one base pair each: the motorcycle pair, then `data/scenes/` in name order."""
    return [budget_base(scene) for scene in (motorcycle_scene(), *kitti_scenes(SCENES_DIR))]


def scene_families(folder: Path) -> dict[str, str]:
    """Scene name -> family from the folder's `manifest.json` (`scene_family`), where it has one."""
    path = Path(folder) / "manifest.json"
    if not path.is_file():
        return {}
    try:
        scenes = json.loads(path.read_text())["scenes"]
        return {s["name"]: s["scene_family"] for s in scenes if "scene_family" in s}
    except (ValueError, KeyError, TypeError) as error:
        raise InputError(f"{path}: not a scene manifest ({error})") from None


def kitti_scenes(folder: Path) -> Iterator[BasePair]:
    """Every `training/image_2/NAME_10.png` of a KITTI-2015-layout folder, at full size; NAME is the scene."""
    root = Path(folder) / "training"
    lefts = sorted((root / "image_2").glob("*_10.png"))
    if not lefts:
        raise InputError(f"{folder}: not a KITTI-2015 folder (no training/image_2/*_10.png)")
    families = scene_families(folder)
    for left_path in lefts:
        right_path = root / "image_3" / left_path.name
        truth_path = root / "disp_occ_0" / left_path.name
        for path in (right_path, truth_path):
            if not path.is_file():
                raise InputError(f"{path}: missing (KITTI layout: training/image_2, image_3, disp_occ_0)")
        left, right, truth = load_rgb(left_path), load_rgb(right_path), read_kitti_png(truth_path)
        check_sizes(left_path.stem, left, right, truth, (left_path, right_path, truth_path))
        scene = left_path.stem.removesuffix("_10")
        yield BasePair(scene, left, right, truth, scene, families.get(scene, scene))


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
        yield BasePair(f"middlebury_{scene.name}", left, right, truth, scene.name, scene.name)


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
