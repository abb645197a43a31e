# SPDX-License-Identifier: Apache-2.0
"""The features of the paper's PredictAll beyond brightness and darkness: GLCM contrast and homogeneity, SSIM."""

from __future__ import annotations

import cv2
import numpy as np
from skimage.feature import graycomatrix, graycoprops
from skimage.metrics import structural_similarity


def texture(image: np.ndarray) -> tuple[float, float]:
    """Contrast and homogeneity of the grey-level co-occurrence matrix (distance 1, four directions, 64 levels)."""
    grey = cv2.cvtColor(image, cv2.COLOR_RGB2GRAY) // 4
    glcm = graycomatrix(grey, [1], [0, np.pi / 4, np.pi / 2, 3 * np.pi / 4], levels=64, symmetric=True, normed=True)
    return float(graycoprops(glcm, "contrast").mean()), float(graycoprops(glcm, "homogeneity").mean())


def extra_features(left: np.ndarray, right: np.ndarray) -> dict[str, float]:
    contrast_l, homogeneity_l = texture(left)
    contrast_r, homogeneity_r = texture(right)
    ssim = structural_similarity(cv2.cvtColor(left, cv2.COLOR_RGB2GRAY), cv2.cvtColor(right, cv2.COLOR_RGB2GRAY), data_range=255)
    return {"contrast_L": contrast_l, "contrast_R": contrast_r, "homogeneity_L": homogeneity_l,
            "homogeneity_R": homogeneity_r, "ssim": float(ssim)}
