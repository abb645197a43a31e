# SPDX-License-Identifier: Apache-2.0
"""`make train`: fit the tree pair on the committed table and write it to rtl/init/."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from ..dataset.licences import free_scenes
from ..errors import InputError
from ..export import confidence_features_for, export_trees
from .confidence import CONFIDENCE_GRIDS, CONFIDENCE_OBJECTIVES, DEFAULT_OBJECTIVE
from .feature_sets import TRAIN_SETS
from .fit import SEED, SELECTION_GRID, fit_trees
from .table import Table, load_table

OBJECTIVE_NAMES = {"mae": "the lowest held-out mean absolute error (confidence)",
                   "low_conf": "the best held-out low_conf (the worse of its precision and recall at CONF_MIN 50; confidence)"}


def describe(table_path: Path, table: Table, scenes: str, feature_set: str) -> str:
    which = " (freely usable scenes only)" if scenes == "free" else ""
    families = f" ({len(table.family_names)} families)" if table.has_family_column else ""
    features = "" if feature_set == "paper" else f"; features {', '.join(TRAIN_SETS[feature_set])} (a TEXTURE=1 build)"
    return (f"{table_path.name}{which}: {len(table.names)} samples of {len(table.scene_names)} scenes{families} in groups "
            f"{', '.join(table.group_names)}; "
            "A = PSMNet (KITTI-2015 checkpoint), B = OpenCV StereoSGBM 3-way; labels and targets from the KITTI 3-pixel error"
            f"{features}")


def train(table_path: Path, out: Path, scenes: str = "all", features: str = "paper", confidence: str = DEFAULT_OBJECTIVE) -> dict:
    """Fit on the table and write the tree folder. `features`: `paper` (B_L, K_L, B_R, K_R; every build) or
    `texture` (those and T_L, T_R; a TEXTURE=1 build). `confidence`: the confidence tree's objective."""
    if features not in TRAIN_SETS:
        raise InputError(f"--features {features}: choose one of {', '.join(TRAIN_SETS)}")
    if confidence not in CONFIDENCE_OBJECTIVES:
        raise InputError(f"--confidence {confidence}: choose one of {', '.join(CONFIDENCE_OBJECTIVES)}")
    table = load_table(table_path)
    names = TRAIN_SETS[features]
    for name in names:
        table.column(name)  # a table without T fails here, before any fitting
    if scenes == "free":
        keep = np.isin(table.scenes, sorted(free_scenes()))
        if not keep.any():
            raise InputError(f"{table_path}: no sample of a freely usable scene (Middlebury or motorcycle)")
        table = table.subset(np.flatnonzero(keep))
    fitted = fit_trees(table, names, confidence)
    extra = {
        "dataset_sha256": table.digest,
        "scenes": scenes,
        "seed": SEED,
        "hyper_parameters": {
            "chosen_by": f"leave-one-{fitted.folds.replace(' ', '-')}-out cross-validation: the lowest held-out mean error "
                         f"of the chosen algorithm (selection), {OBJECTIVE_NAMES[confidence]}",
            "selection": fitted.selection_params, "selection_grid": SELECTION_GRID,
            "selection_cv_error": round(fitted.selection_cv_error, 6),
            "confidence": fitted.confidence_params, "confidence_grid": CONFIDENCE_GRIDS[confidence],
            "confidence_cv_mae": round(fitted.confidence_cv_mae, 6),
        },
    }
    if confidence != DEFAULT_OBJECTIVE:
        extra["hyper_parameters"]["confidence_objective"] = confidence
    export_trees(fitted.selection, fitted.confidence, out, describe(table_path, table, scenes, features),
                 classes=("A: CNN (PSMNet)", "B: SGM (OpenCV SGBM)"), extra=extra, features=names,
                 confidence_features=confidence_features_for(names))
    return json.loads((out / "manifest.json").read_text())
