"""Where the stereo pairs with ground truth come from: the embedded default, KITTI-2015, Middlebury 2014."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from ..errors import InputError
from ..imageio import load_rgb
from .disparity_io import read_kitti_png, read_pfm


@dataclass(frozen=True)
class BasePair:
    """One view pair with ground-truth disparity of the left view (inf where unknown)."""

    name: str
    left: np.ndarray
    right: np.ndarray
    truth: np.ndarray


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
    return BasePair(name, left, right, truth)


def cropped(pair: BasePair, top: int, left_col: int, height: int, width: int, name: str) -> BasePair:
    window = (slice(top, top + height), slice(left_col, left_col + width))
    return BasePair(name, pair.left[window].copy(), pair.right[window].copy(), pair.truth[window].copy())


def default_bases() -> list[BasePair]:
    """The motorcycle pair at two scales and in four full-resolution crops (disparities up to 60 px)."""
    from skimage import data

    left, right, truth = data.stereo_motorcycle()
    full = BasePair("motorcycle", np.ascontiguousarray(left), np.ascontiguousarray(right), truth.astype(np.float32))
    h, w = left.shape[:2]
    bases = [scaled(full, 0.5, "motorcycle_s050"), scaled(full, 0.4, "motorcycle_s040")]
    for index, (top, col) in enumerate(((0, 0), (0, w - 384), (h - 256, 0), (h - 256, w - 384))):
        bases.append(cropped(full, top, col, 256, 384, f"motorcycle_crop{index}"))
    return bases


def kitti_bases(folder: Path) -> Iterator[BasePair]:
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
        yield BasePair(f"kitti_{left_path.stem}", left, right, truth)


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
        yield BasePair(f"middlebury_{scene.name}", left, right, truth)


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
