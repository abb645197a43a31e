# SPDX-License-Identifier: Apache-2.0
"""KITTI's 3-pixel error, with invalid predictions filled as the development kit does."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

ABS_THRESHOLD = 3.0
REL_THRESHOLD = 0.05


def fill_background(disparity: np.ndarray) -> np.ndarray:
    """The devkit's interpolateBackground: a gap inside a row takes the smaller
    (farther) of its two neighbours; row ends, then column ends, extend the
    nearest valid value. Invalid means negative or not finite."""
    d = np.where(np.isfinite(disparity), disparity, -1).astype(np.float32)
    h, w = d.shape
    for v in range(h):
        row = d[v]
        valid = np.flatnonzero(row >= 0)
        if valid.size == 0:
            continue
        # Interior gaps: between consecutive valid pixels more than one apart.
        gaps = np.flatnonzero(np.diff(valid) > 1)
        for g in gaps:
            a, b = valid[g], valid[g + 1]
            row[a + 1 : b] = min(row[a], row[b])
        row[: valid[0]] = row[valid[0]]
        row[valid[-1] + 1 :] = row[valid[-1]]
    for u in range(w):
        column = d[:, u]
        valid = np.flatnonzero(column >= 0)
        if valid.size == 0:
            continue
        column[: valid[0]] = column[valid[0]]
        column[valid[-1] + 1 :] = column[valid[-1]]
    return d


@dataclass(frozen=True)
class Score:
    error: float    # percent of ground-truth pixels that are wrong
    density: float  # percent of pixels the algorithm gave a valid disparity


def three_pixel_error(disparity: np.ndarray, truth: np.ndarray) -> Score:
    """Ground truth: positive and finite where known (0, inf or NaN: unknown)."""
    if disparity.shape != truth.shape:
        raise ValueError(f"disparity {disparity.shape} and ground truth {truth.shape} differ in size")
    valid_prediction = np.isfinite(disparity) & (disparity >= 0)
    filled = fill_background(disparity) if not valid_prediction.all() else disparity.astype(np.float32)
    known = np.isfinite(truth) & (truth > 0)
    if not known.any():
        raise ValueError("the ground truth has no valid pixel")
    diff = np.abs(filled - truth)
    wrong = known & (diff > ABS_THRESHOLD) & (diff > REL_THRESHOLD * np.where(known, truth, 0))
    # A row with no valid prediction stays invalid after filling: count it as wrong.
    wrong |= known & (filled < 0)
    return Score(100.0 * np.count_nonzero(wrong) / np.count_nonzero(known), 100.0 * float(valid_prediction.mean()))
