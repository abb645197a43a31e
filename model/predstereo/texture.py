# SPDX-License-Identifier: Apache-2.0
"""The texture feature T of SPEC section 8, bit-exact with the RTL.

T is the mean grey-level step between the neighbouring valid slots of a
stream line, in 8.12 fixed point. Pairs never span two lines, so the sums
depend on how the frame is cut into lines: the image path cuts the raster
order into lines of 21 exactly as `stream.pack_pair` does.
"""

from __future__ import annotations

import numpy as np

from .constants import GREY_SHIFT, PIXELS_PER_LINE, TEXTURE_FRACTION_BITS


def grey(r: np.ndarray, g: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(r + 2g + b) >> 2 per pixel; int16 holds the 10-bit sum."""
    return (r.astype(np.int16) + 2 * g.astype(np.int16) + b.astype(np.int16)) >> GREY_SHIFT


def image_texture_sums(image: np.ndarray) -> tuple[int, int]:
    """E and Q of one HxWx3 image streamed as raster-order lines of 21 pixels."""
    pixels = image.reshape(-1, 3)
    n = pixels.shape[0]
    y = grey(pixels[:, 0], pixels[:, 1], pixels[:, 2])
    steps = np.abs(np.diff(y))
    # Step p joins pixels p and p+1; where p+1 opens a new line the two sit in different lines.
    across = steps[PIXELS_PER_LINE - 1 :: PIXELS_PER_LINE]
    total = int(steps.sum(dtype=np.int64)) - int(across.sum(dtype=np.int64))
    return total, n - -(-n // PIXELS_PER_LINE)


def line_step_sums(channels: np.ndarray, count: np.ndarray) -> np.ndarray:
    """Per beat and image (beats, 2): the sum of |y[p+1] - y[p]| over the pairs p + 1 < count.

    `channels` is (beats, 2, 3, 21), the R, G and B slots of both lines; a
    count of 0 (a rejected line) gives 0."""
    y = grey(channels[:, :, 0], channels[:, :, 1], channels[:, :, 2])
    steps = np.abs(np.diff(y, axis=2))
    valid = np.arange(1, PIXELS_PER_LINE)[None, :] < count[:, None]
    return np.where(valid[:, None, :], steps, 0).sum(axis=2, dtype=np.int64)


def texture_from_sums(steps: np.ndarray, pairs: np.ndarray) -> np.ndarray:
    """floor(E * 2^12 / Q); 0 where Q is 0 (frames of one-pixel lines, or no counted line)."""
    pairs = np.asarray(pairs, np.int64)
    return np.where(pairs > 0, (np.asarray(steps, np.int64) << TEXTURE_FRACTION_BITS) // np.maximum(pairs, 1), 0)
