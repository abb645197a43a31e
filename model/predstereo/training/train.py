# SPDX-License-Identifier: Apache-2.0
"""`make train`: fit the tree pair on the committed table and write it to rtl/init/."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from ..dataset.licences import free_scenes
from ..errors import InputError
from ..export import export_trees
from .fit import CONFIDENCE_GRID, SEED, SELECTION_GRID, fit_trees
from .table import load_table


def train(table_path: Path, out: Path, scenes: str = "all") -> dict:
    table = load_table(table_path)
    if scenes == "free":
        keep = np.isin(table.scenes, sorted(free_scenes()))
        if not keep.any():
            raise InputError(f"{table_path}: no sample of a freely usable scene (Middlebury or motorcycle)")
        table = table.subset(np.flatnonzero(keep))
    fitted = fit_trees(table)
    which = " (freely usable scenes only)" if scenes == "free" else ""
    description = (f"{table_path.name}{which}: {len(table.names)} samples of {len(table.scene_names)} scenes in groups "
                   f"{', '.join(table.group_names)}; "
                   "A = PSMNet (KITTI-2015 checkpoint), B = OpenCV StereoSGBM 3-way; labels and targets from the KITTI 3-pixel error")
    extra = {
        "dataset_sha256": table.digest,
        "scenes": scenes,
        "seed": SEED,
        "hyper_parameters": {
            "chosen_by": f"leave-one-{fitted.folds.replace(' ', '-')}-out cross-validation: the lowest held-out mean error "
                         "of the chosen algorithm (selection), the lowest held-out mean absolute error (confidence)",
            "selection": fitted.selection_params, "selection_grid": SELECTION_GRID,
            "selection_cv_error": round(fitted.selection_cv_error, 6),
            "confidence": fitted.confidence_params, "confidence_grid": CONFIDENCE_GRID,
            "confidence_cv_mae": round(fitted.confidence_cv_mae, 6),
        },
    }
    export_trees(fitted.selection, fitted.confidence, out, description, classes=("A: CNN (PSMNet)", "B: SGM (OpenCV SGBM)"),
                 extra=extra)
    return json.loads((out / "manifest.json").read_text())
