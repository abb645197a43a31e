# SPDX-License-Identifier: Apache-2.0
"""The feature sets a predictor may be trained on, by name."""

from __future__ import annotations

from pathlib import Path

from ..constants import FEATURE_NAMES, TEXTURE_NAMES
from .table import ALL_FEATURES, Table

PAPER = FEATURE_NAMES
TEXTURE = (*FEATURE_NAMES, *TEXTURE_NAMES)
# What `predstereo train --features` offers: the hardware's own features, per build.
TRAIN_SETS = {"paper": PAPER, "texture": TEXTURE}


def predict_all_features(table: Table) -> tuple[str, ...]:
    """PredictAll's: every feature of the table, the texture ones where it has them."""
    return (*ALL_FEATURES, *TEXTURE_NAMES) if table.has_texture else ALL_FEATURES


def missing_texture_reason(table: Table) -> str:
    return f"{Path(table.source).name} has no T_L, T_R columns (a table from before the texture features); rebuild it with make dataset"
