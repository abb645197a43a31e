# SPDX-License-Identifier: Apache-2.0
"""From fitted scikit-learn trees to the hardware's tree registers.

The selection predictor is a two-class `DecisionTreeClassifier`, the
confidence predictor a `DecisionTreeRegressor` with values in percent. Each
is trained on named columns (by default the paper's B_L, K_L, B_R, K_R, and
the confidence tree adds `label`); the names map the tree's columns to the
hardware's feature slots: B_L 0, K_L 1, B_R 2, K_R 3, label 4, T_L 5, T_R 6
(SPEC sections 3 and 8). Anything the hardware cannot hold exactly is refused
with a one-line reason.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from . import __version__
from .constants import FEATURE_NAMES, HARDWARE_SLOTS, LABEL_NAME
from .errors import InputError
from .tree import CompleteTree, from_sklearn, pad
from .treefiles import TreePair, write_manifest, write_tree_files

CONFIDENCE_FEATURES = (*FEATURE_NAMES, LABEL_NAME)


def confidence_features_for(selection_features: Sequence[str]) -> tuple[str, ...]:
    """The confidence tree's columns: the selection tree's, then the label."""
    return (*selection_features, LABEL_NAME)


def check_fitted(estimator: object, what: str, kind: str) -> None:
    if not hasattr(estimator, "tree_"):
        raise InputError(f"{what}: not a fitted scikit-learn decision tree (got {type(estimator).__name__})")
    if kind == "classifier" and not hasattr(estimator, "classes_"):
        raise InputError(f"{what}: a regressor where a DecisionTreeClassifier is expected")
    if kind == "regressor" and hasattr(estimator, "classes_"):
        raise InputError(f"{what}: a classifier where a DecisionTreeRegressor is expected")
    if getattr(estimator, "n_outputs_", 1) != 1:
        raise InputError(f"{what}: {estimator.n_outputs_} outputs; the hardware predicts one")  # type: ignore[attr-defined]


def column_names(estimator: object, what: str, features: Sequence[str] | None, default: Sequence[str]) -> tuple[str, ...]:
    """The names of the tree's columns: those given, else those it was fitted with (a DataFrame), else `default`."""
    own = getattr(estimator, "feature_names_in_", None)
    if features is None:
        return tuple(str(n) for n in own) if own is not None else tuple(default)
    if own is not None and [str(n) for n in own] != list(features):
        raise InputError(f"{what}: fitted on columns {', '.join(map(str, own))}, not {', '.join(features)}")
    return tuple(features)


def hardware_slots(names: Sequence[str], what: str, allow_label: bool) -> list[int]:
    """The feature slot of every named column; unknown, repeated or (in the selection pass) label columns are refused."""
    for name in names:
        if name not in HARDWARE_SLOTS:
            raise InputError(f"{what}: unknown feature {name!r}; the hardware has {', '.join(HARDWARE_SLOTS)}")
        if name == LABEL_NAME and not allow_label:
            raise InputError(f"{what}: the selection pass cannot test the label (slot 4 reads 0 there)")
    repeated = sorted({n for n in names if list(names).count(n) > 1})
    if repeated:
        raise InputError(f"{what}: feature {repeated[0]!r} is named twice")
    return [HARDWARE_SLOTS[name] for name in names]


def checked_columns(estimator: object, what: str, features: Sequence[str] | None, default: Sequence[str],
                    allow_label: bool) -> tuple[tuple[str, ...], list[int]]:
    names = column_names(estimator, what, features, default)
    slots = hardware_slots(names, what, allow_label)
    trained = int(estimator.n_features_in_)  # type: ignore[attr-defined]
    # Named columns must be all the columns; only the default names may run past a tree fitted on fewer.
    named = features is not None or hasattr(estimator, "feature_names_in_")
    if trained > len(names) or (named and trained != len(names)):
        raise InputError(f"{what}: trained on {trained} features, but {len(names)} are named ({', '.join(names)})")
    return names, slots


def selection_tree(estimator: object, what: str = "selection", features: Sequence[str] | None = None) -> CompleteTree:
    """`features`: the training columns in order (default: the estimator's own names, else B_L, K_L, B_R, K_R)."""
    check_fitted(estimator, what, "classifier")
    classes = list(estimator.classes_)  # type: ignore[attr-defined]
    if len(classes) != 2:
        raise InputError(f"{what}: {len(classes)} classes; the hardware chooses between two algorithms")
    _, slots = checked_columns(estimator, what, features, FEATURE_NAMES, allow_label=False)
    plain = from_sklearn(estimator)
    # predict() picks the first class of largest weight; so does this.
    labels = np.argmax(plain.value[:, 0, :], axis=1)
    return pad(plain, labels, slots, what)


def confidence_tree(estimator: object, what: str = "confidence", features: Sequence[str] | None = None) -> CompleteTree:
    """`features`: the training columns in order (default: the estimator's own names, else B_L, K_L, B_R, K_R, label)."""
    check_fitted(estimator, what, "regressor")
    _, slots = checked_columns(estimator, what, features, CONFIDENCE_FEATURES, allow_label=True)
    plain = from_sklearn(estimator)
    leaves = plain.children_left == -1
    values = plain.value[:, 0, 0]
    if np.any(~np.isfinite(values[leaves])) or np.any(values[leaves] < 0) or np.any(values[leaves] > 100):
        bad = values[leaves][(values[leaves] < 0) | (values[leaves] > 100) | ~np.isfinite(values[leaves])][0]
        raise InputError(f"{what}: a leaf predicts {bad}; confidences must be percentages in 0..100")
    rounded = np.array([math.floor(v + 0.5) for v in values], np.int64)
    return pad(plain, rounded, slots, what)


def sklearn_version() -> str:
    import sklearn

    return sklearn.__version__


def export_trees(selection: object, confidence: object, out: Path, description: str, classes: tuple[str, str] | None = None,
                 extra: dict | None = None, features: Sequence[str] | None = None,
                 confidence_features: Sequence[str] | None = None) -> TreePair:
    """Writes the four .mem files and manifest.json for a fitted tree pair.

    `features` names the selection tree's training columns in order and
    `confidence_features` the confidence tree's (default: those, then `label`);
    both default to the trees' own names, else the paper's four (and label).
    Everything is checked before a file is written."""
    sel_names, _ = checked_columns(selection, "selection", features, FEATURE_NAMES, allow_label=False)
    if confidence_features is None and features is not None and not hasattr(confidence, "feature_names_in_"):
        confidence_features = confidence_features_for(sel_names)
    conf_names, _ = checked_columns(confidence, "confidence", confidence_features, confidence_features_for(sel_names),
                                    allow_label=True)
    pair = TreePair(selection_tree(selection, features=sel_names), confidence_tree(confidence, features=conf_names))
    digests = write_tree_files(out, pair)
    class_names = classes or tuple(str(c) for c in selection.classes_)  # type: ignore[attr-defined]
    manifest = {
        "format": "predstereo-tree/1",
        "features": {"selection": list(sel_names), "confidence": list(conf_names)},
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
