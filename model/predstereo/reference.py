# SPDX-License-Identifier: Apache-2.0
"""The paper's float definitions of the two features, as an independent check.

Perceived brightness is sqrt(0.241 r^2 + 0.691 g^2 + 0.068 b^2) of the channel
means on the 0..255 scale; the dark share is the percentage of pixels whose
three channels are all <= 15. Nothing here shares code with `features`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .constants import BRIGHTNESS_SHIFT, DARK_FRACTION_BITS, MEAN_FRACTION_BITS, PAPER_COEFFS


@dataclass(frozen=True)
class FloatFeatures:
    brightness: float
    dark_percent: float


def float_features(image: np.ndarray) -> FloatFeatures:
    pixels = image.reshape(-1, 3).astype(np.float64)
    means = pixels.mean(axis=0)
    brightness = float(np.sqrt(np.dot(PAPER_COEFFS, means**2)))
    dark = np.all(pixels <= 15.0, axis=1).mean() * 100.0
    return FloatFeatures(brightness, float(dark))


def brightness_of(b_feature: int) -> float:
    """The brightness (0..255) that an integer B stands for: B is about 16 * brightness^2."""
    scale = float(1 << (BRIGHTNESS_SHIFT - 2 * MEAN_FRACTION_BITS))
    return float(np.sqrt(b_feature / scale))


def dark_percent_of(k_feature: int) -> float:
    """The dark share in percent that an integer K stands for."""
    return k_feature * 100.0 / (1 << DARK_FRACTION_BITS)
