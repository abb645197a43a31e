# SPDX-License-Identifier: Apache-2.0
"""The embedded default data: the Middlebury 2014 motorcycle pair bundled with scikit-image."""

from __future__ import annotations

import numpy as np

DEFAULT_PAIR_NAME = "Middlebury 2014 motorcycle (scikit-image)"


def default_pair() -> tuple[np.ndarray, np.ndarray]:
    """Left and right views, 500x741x3 uint8 RGB; loads from disk, no network."""
    from skimage import data

    left, right, _ = data.stereo_motorcycle()
    return np.ascontiguousarray(left), np.ascontiguousarray(right)
