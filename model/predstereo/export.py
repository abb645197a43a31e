# SPDX-License-Identifier: Apache-2.0
"""From fitted scikit-learn trees to the hardware's tree registers.

The selection predictor is a two-class `DecisionTreeClassifier` on
features 0..3; the confidence predictor a `DecisionTreeRegressor` on
features 0..3 plus the label as feature 4, with values in percent. Anything
the hardware cannot hold exactly is refused with a one-line reason.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from . import __version__
from .constants import FEATURE_NAMES
from .errors import InputError
from .tree import LABEL_FEATURE, CompleteTree, from_sklearn, pad
from .treefiles import TreePair, write_manifest, write_tree_files

CONFIDENCE_FEATURES = (*FEATURE_NAMES, "label")


def check_fitted(estimator: object, what: str, kind: str) -> None:
    if not hasattr(estimator, "tree_"):
        raise InputError(f"{what}: not a fitted scikit-learn decision tree (got {type(estimator).__name__})")
    if kind == "classifier" and not hasattr(estimator, "classes_"):
        raise InputError(f"{what}: a regressor where a DecisionTreeClassifier is expected")
    if kind == "regressor" and hasattr(estimator, "classes_"):
        raise InputError(f"{what}: a classifier where a DecisionTreeRegressor is expected")
    if getattr(estimator, "n_outputs_", 1) != 1:
        raise InputError(f"{what}: {estimator.n_outputs_} outputs; the hardware predicts one")  # type: ignore[attr-defined]


def selection_tree(estimator: object, what: str = "selection") -> CompleteTree:
    check_fitted(estimator, what, "classifier")
    classes = list(estimator.classes_)  # type: ignore[attr-defined]
    if len(classes) != 2:
        raise InputError(f"{what}: {len(classes)} classes; the hardware chooses between two algorithms")
    if estimator.n_features_in_ > len(FEATURE_NAMES):  # type: ignore[attr-defined]
        raise InputError(f"{what}: trained on {estimator.n_features_in_} features; the selection tree takes B_L, K_L, B_R, K_R")  # type: ignore[attr-defined]
    plain = from_sklearn(estimator)
    # predict() picks the first class of largest weight; so does this.
    labels = np.argmax(plain.value[:, 0, :], axis=1)
    return pad(plain, labels, len(FEATURE_NAMES) - 1, what)


def confidence_tree(estimator: object, what: str = "confidence") -> CompleteTree:
    check_fitted(estimator, what, "regressor")
    if estimator.n_features_in_ > len(CONFIDENCE_FEATURES):  # type: ignore[attr-defined]
        raise InputError(f"{what}: trained on {estimator.n_features_in_} features; the confidence tree takes B_L, K_L, B_R, K_R, label")  # type: ignore[attr-defined]
    plain = from_sklearn(estimator)
    leaves = plain.children_left == -1
    values = plain.value[:, 0, 0]
    if np.any(~np.isfinite(values[leaves])) or np.any(values[leaves] < 0) or np.any(values[leaves] > 100):
        bad = values[leaves][(values[leaves] < 0) | (values[leaves] > 100) | ~np.isfinite(values[leaves])][0]
        raise InputError(f"{what}: a leaf predicts {bad}; confidences must be percentages in 0..100")
    rounded = np.array([math.floor(v + 0.5) for v in values], np.int64)
    return pad(plain, rounded, LABEL_FEATURE, what)


def sklearn_version() -> str:
    import sklearn

    return sklearn.__version__


def export_trees(selection: object, confidence: object, out: Path, description: str, classes: tuple[str, str] | None = None,
                 extra: dict | None = None) -> TreePair:
    """Writes the four .mem files and manifest.json for a fitted tree pair."""
    pair = TreePair(selection_tree(selection), confidence_tree(confidence))
    digests = write_tree_files(out, pair)
    class_names = classes or tuple(str(c) for c in selection.classes_)  # type: ignore[attr-defined]
    manifest = {
        "format": "predstereo-tree/1",
        "features": {"selection": list(FEATURE_NAMES), "confidence": list(CONFIDENCE_FEATURES)},
        "classes": {"0": class_names[0], "1": class_names[1]},
        "training_data": description,
        "selection": {"depth": int(selection.get_depth()), "leaves": int(selection.get_n_leaves())},  # type: ignore[attr-defined]
        "confidence": {"depth": int(confidence.get_depth()), "leaves": int(confidence.get_n_leaves())},  # type: ignore[attr-defined]
        "scikit_learn": sklearn_version(),
        "predstereo": __version__,
        "sha256": digests,
    }
    manifest.update(extra or {})
    write_manifest(out, manifest)
    return pair


def load_estimator(path: Path, what: str) -> object:
    import joblib

    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: no such file")
    try:
        return joblib.load(path)
    except Exception as error:  # joblib raises many kinds for a file that is not its own
        raise InputError(f"{path}: cannot load the {what} model with joblib ({type(error).__name__})") from None
