# SPDX-License-Identifier: Apache-2.0
"""Loading stereo images with OpenCV and refusing what the hardware cannot take."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from .constants import MAX_FRAME_PIXELS
from .errors import InputError

EXPECTED = "an 8-bit, 3-channel colour image (PNG, JPEG or PPM)"


def load_rgb(path: str | Path) -> np.ndarray:
    """An 8-bit RGB image as HxWx3 uint8, or InputError naming the file and the problem."""
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: no such file")
    raw = np.fromfile(path, dtype=np.uint8)
    if raw.size == 0:
        raise InputError(f"{path}: the file is empty")
    image = cv2.imdecode(raw, cv2.IMREAD_UNCHANGED)
    if image is None:
        raise InputError(f"{path}: not a readable image; expected {EXPECTED}")
    if image.size == 0:
        raise InputError(f"{path}: the image has no pixels")
    if image.dtype != np.uint8:
        raise InputError(f"{path}: {image.dtype} samples; expected {EXPECTED}")
    if image.ndim == 2 or image.shape[2] == 1:
        raise InputError(f"{path}: a grayscale image; expected {EXPECTED}")
    if image.shape[2] == 4:
        raise InputError(f"{path}: the image has an alpha channel; expected {EXPECTED}")
    if image.shape[2] != 3:
        raise InputError(f"{path}: {image.shape[2]} channels; expected {EXPECTED}")
    return np.ascontiguousarray(image[:, :, ::-1])


def check_pair(left: np.ndarray, right: np.ndarray, names: tuple[str, str] = ("left", "right")) -> None:
    if left.shape != right.shape:
        raise InputError(
            f"{names[0]} is {left.shape[1]}x{left.shape[0]} but {names[1]} is {right.shape[1]}x{right.shape[0]}; "
            "a stereo pair must be one size"
        )
    pixels = left.shape[0] * left.shape[1]
    if pixels == 0:
        raise InputError(f"{names[0]}: the image has no pixels")
    if pixels > MAX_FRAME_PIXELS:
        raise InputError(
            f"{names[0]}: {left.shape[1]}x{left.shape[0]} is {pixels} pixels; the block counts at most {MAX_FRAME_PIXELS} (2^24-1) a frame"
        )


def load_pair(left: str | Path, right: str | Path) -> tuple[np.ndarray, np.ndarray]:
    l_img, r_img = load_rgb(left), load_rgb(right)
    check_pair(l_img, r_img, (str(left), str(right)))
    return l_img, r_img
