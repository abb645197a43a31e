# SPDX-License-Identifier: Apache-2.0
"""Reading and writing disparity maps: KITTI uint16 PNG (d*256, 0 = none), .npy and .pfm."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from ..errors import InputError


def read_pfm(path: Path) -> np.ndarray:
    with open(path, "rb") as f:
        header = f.readline().strip()
        if header not in (b"Pf", b"PF"):
            raise InputError(f"{path}: not a PFM file")
        try:
            width, height = (int(v) for v in f.readline().split())
            scale = float(f.readline().strip())
        except ValueError:
            raise InputError(f"{path}: broken PFM header") from None
        data = np.fromfile(f, "<f4" if scale < 0 else ">f4")
    channels = 3 if header == b"PF" else 1
    if data.size != width * height * channels:
        raise InputError(f"{path}: PFM holds {data.size} values, header says {width}x{height}x{channels}")
    image = data.reshape(height, width, channels)[::-1, :, 0]  # PFM rows run bottom to top
    return np.ascontiguousarray(image, np.float32)


def write_pfm(path: Path, disparity: np.ndarray) -> None:
    h, w = disparity.shape
    with open(path, "wb") as f:
        f.write(f"Pf\n{w} {h}\n-1.0\n".encode())
        np.ascontiguousarray(disparity[::-1], "<f4").tofile(f)


def read_kitti_png(path: Path) -> np.ndarray:
    raw = cv2.imread(str(path), cv2.IMREAD_UNCHANGED)
    if raw is None:
        raise InputError(f"{path}: not a readable image")
    if raw.dtype != np.uint16 or raw.ndim != 2:
        raise InputError(f"{path}: a KITTI disparity is a 16-bit single-channel PNG, this is {raw.dtype} with shape {raw.shape}")
    d = raw.astype(np.float32) / 256.0
    d[raw == 0] = np.inf  # unknown
    return d


def write_kitti_png(path: Path, disparity: np.ndarray) -> None:
    d = np.where(np.isfinite(disparity) & (disparity > 0), disparity, 0)
    cv2.imwrite(str(path), np.clip(np.round(d * 256), 0, 65535).astype(np.uint16))


def read_disparity(path: Path) -> np.ndarray:
    """Any of the three formats; unknown pixels come back as inf (prediction files: as stored)."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: no such file")
    suffix = path.suffix.lower()
    if suffix == ".npy":
        try:
            d = np.load(path)
        except ValueError:
            raise InputError(f"{path}: not a numpy array file") from None
        if d.ndim != 2:
            raise InputError(f"{path}: a disparity map is 2-D, this array is {d.shape}")
        return d.astype(np.float32)
    if suffix == ".pfm":
        return read_pfm(path)
    if suffix == ".png":
        return read_kitti_png(path)
    raise InputError(f"{path}: unknown disparity format (use a KITTI uint16 .png, .npy or .pfm)")
