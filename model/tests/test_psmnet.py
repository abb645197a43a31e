# SPDX-License-Identifier: Apache-2.0
"""PSMNet with the real checkpoint, and rebuilding rows of the committed table from scratch (needs make cnn)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from predstereo.dataset.algorithms import Sgbm
from predstereo.dataset.metrics import three_pixel_error
from predstereo.paths import REPO_ROOT

pytest.importorskip("torch", reason="the cnn extra (make cnn) is not installed")


def test_psmnet_weights_are_really_in_use() -> None:
    from predstereo.dataset.psmnet import PSMNetMatcher
    from predstereo.dataset.sources import BasePair, cropped, scaled
    from skimage import data

    left, right, truth = data.stereo_motorcycle()
    half = scaled(BasePair("m", left, right, truth.astype(np.float32)), 0.5, "half")
    crop = cropped(half, 0, 100, 250, 256, "crop")
    error = three_pixel_error(PSMNetMatcher()(crop.left, crop.right), crop.truth).error
    # Random weights give about 90 %; the KITTI checkpoint about 10 % on this pair.
    assert error < 20.0, error


def test_rebuilding_rows_matches_the_committed_table(tmp_path: Path) -> None:
    from predstereo.dataset.algorithms import Psmnet
    from predstereo.dataset.build import DisparityCache, label_row, plan_samples, read_csv
    from predstereo.dataset.sources import DEFAULT_SEEDS, default_bases

    committed = {row["sample"]: row for row in read_csv(REPO_ROOT / "data" / "default.csv")}
    plans = plan_samples(default_bases(), DEFAULT_SEEDS["default"])
    assert [p.name for p in plans] == list(committed), "the committed table is the default plan, in order"
    cache = DisparityCache(tmp_path)
    for plan in (plans[0], plans[37], plans[-1]):
        row = label_row(plan, Psmnet(), Sgbm(), cache)
        want = committed[plan.name]
        for key in ("scene", "base", "B_L", "K_L", "B_R", "K_R", "N", "label"):
            assert str(row[key]) == want[key], key
        for key in ("err_a", "err_b", "confidence"):
            assert row[key] == pytest.approx(float(want[key]), abs=0.05), key
