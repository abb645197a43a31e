# SPDX-License-Identifier: Apache-2.0
"""The paper's experiments on a labelled table, measured on data the trees never saw.

Two held-out views, each nested (hyper-parameters chosen by cross-validation
inside every training fold, never on the test fold):

* **held-out scenes** (leave-one-scene-out, the headline): train on every
  augmentation group of the other scenes, test on a scene never seen in any
  crop, scale or weather. This is the paper's section 6.4 protocol (train on
  the augmented dataset, test on unseen frames) without the leak of near
  copies of a test frame in the training set.
* **unseen weather** (leave-one-augmentation-group-out): the tree never sees
  fog when it is tested on fog; harsher, and the protocol of the paper's
  Table 3.

Table 3: accuracy of six classifiers per held-out group, plus their
accuracy on held-out scenes. Table 6: mean 3-pixel error per group of each
scheme (the CNN alone, SGM alone, CNN then SGM for two frames, random,
perfect, PredictAll, PredStereo). PredStereo is the exported integer tree
run by the golden model, so its numbers are the hardware's.
"""

from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np
from joblib import Parallel, delayed
from sklearn.ensemble import AdaBoostClassifier
from sklearn.linear_model import LogisticRegression
from sklearn.neighbors import KNeighborsClassifier
from sklearn.neural_network import MLPClassifier
from sklearn.pipeline import make_pipeline
from sklearn.preprocessing import StandardScaler
from sklearn.svm import SVC
from sklearn.tree import DecisionTreeClassifier

from ..errors import InputError
from ..export import confidence_tree, selection_tree
from ..predictor import DEFAULT_CONF_MIN, predict
from ..treefiles import TreePair
from .bounds import bounds
from .fit import SEED, choose_confidence, choose_selection, fit_confidence, fit_selection, splits_by
from .table import ALL_FEATURES, Table

CRUCIAL_MARGIN = 5.0  # percentage points between the two algorithms' errors
SCHEMES = ("cnn", "sgm", "cnn_sgm", "random", "perfect", "predict_all", "predstereo")
VIEWS = {"scene": "held-out scenes (leave-one-scene-out)", "group": "unseen weather (leave-one-augmentation-group-out)"}
# KITTI's camera (paper section 6.5) and the half-speedometer rule.
BASELINE_M = 0.54
FOCAL_PX = 721.0
SPEED_KMH = 70.0
BUFFER_S = 1.8
DISTANCES_M = (10, 20, 30, 40, 50)
# Outer folds run side by side, one per core (the results do not depend on it).
WORKERS = min(2, os.cpu_count() or 1)
# Scenes whose frames the PSMNet checkpoint was fine-tuned on (docs/DATASET.md).
FINE_TUNED_PREFIX = "kitti2015-"


def classifiers() -> dict[str, object]:
    return {
        "MLP": make_pipeline(StandardScaler(), MLPClassifier(hidden_layer_sizes=(16, 16), max_iter=2000, random_state=SEED)),
        "SVM": make_pipeline(StandardScaler(), SVC(C=1.0, gamma="scale", random_state=SEED)),
        "KNN": make_pipeline(StandardScaler(), KNeighborsClassifier(n_neighbors=5)),
        "LR": make_pipeline(StandardScaler(), LogisticRegression(max_iter=2000)),
        "AdaBoost": AdaBoostClassifier(n_estimators=50, random_state=SEED),
    }


def fold_of(table: Table, view: str) -> np.ndarray:
    return table.scenes if view == "scene" else table.groups


@dataclass
class Predictions:
    predstereo_label: np.ndarray
    predstereo_confidence: np.ndarray
    predict_all_label: np.ndarray
    confidence_if: np.ndarray  # (n, 2): the hardware's confidence when the label is 0 (the CNN) and 1 (SGM)
    chosen: list[dict]  # the hyper-parameters each outer fold chose


def fold_predictions(table: Table, train_idx: np.ndarray, test_idx: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray,
                                                                                          np.ndarray, dict]:
    """One outer fold: hyper-parameters chosen on the training part only (nested), fit on it, predict the test part."""
    train = table.subset(train_idx)
    sel_params, _ = choose_selection(train)
    conf_params, _ = choose_confidence(train)
    all_params, _ = choose_selection(train, "x_all")
    trees = TreePair(selection_tree(fit_selection(train, sel_params)), confidence_tree(fit_confidence(train, conf_params)))
    x = table.x[test_idx]
    got = predict(trees, x)
    label_all = fit_selection(train, all_params, "x_all").predict(table.x_all[test_idx])
    confidence_if = np.column_stack([trees.confidence.evaluate(np.column_stack([x, np.full(len(x), label)])) for label in (0, 1)])
    return got.label, got.confidence, label_all, confidence_if, {"selection": sel_params, "confidence": conf_params,
                                                                 "predict_all": all_params}


def held_out_predictions(table: Table, view: str, workers: int = WORKERS) -> Predictions:
    """Every sample predicted by trees that never saw its fold (its scene, or its augmentation group)."""
    n = len(table.names)
    label, confidence, label_all = np.zeros(n, np.int64), np.zeros(n, np.int64), np.zeros(n, np.int64)
    confidence_if = np.zeros((n, 2), np.int64)
    splits = splits_by(fold_of(table, view))
    if workers > 1:
        results = Parallel(n_jobs=workers)(delayed(fold_predictions)(table, tr, te) for tr, te in splits)
    else:
        results = [fold_predictions(table, tr, te) for tr, te in splits]
    chosen = []
    for (_, test_idx), (fold_label, fold_conf, fold_all, fold_if, params) in zip(splits, results, strict=True):
        label[test_idx], confidence[test_idx], label_all[test_idx], confidence_if[test_idx] = fold_label, fold_conf, fold_all, fold_if
        chosen.append({"held_out": str(fold_of(table, view)[test_idx][0]), **params})
    return Predictions(label, confidence, label_all, confidence_if, chosen)


def held_out_accuracy(table: Table, model: object, view: str) -> np.ndarray:
    correct = np.zeros(len(table.names))
    for train_idx, test_idx in splits_by(fold_of(table, view)):
        if len(set(table.label[train_idx].tolist())) < 2:
            guess = np.full(len(test_idx), table.label[train_idx][0])
        else:
            guess = model.fit(table.x[train_idx], table.label[train_idx]).predict(table.x[test_idx])  # type: ignore[attr-defined]
        correct[test_idx] = guess == table.label[test_idx]
    return correct


def table3(table: Table, by_group: Predictions, by_scene: Predictions) -> dict[str, dict[str, float]]:
    """Accuracy per held-out augmentation group (the paper's protocol), and `held_out_scenes`: on unseen scenes."""
    out = {}
    for name, model in classifiers().items():
        out[name] = table.per_group(100 * held_out_accuracy(table, model, "group"))
        out[name]["held_out_scenes"] = float(100 * held_out_accuracy(table, model, "scene").mean())
    out["DT"] = table.per_group(100 * (by_group.predstereo_label == table.label))
    out["DT"]["held_out_scenes"] = float(100 * (by_scene.predstereo_label == table.label).mean())
    return out


def cnn_then_sgm(table: Table) -> np.ndarray:
    """The CNN on the first frame of every three, SGM on the next two, within each group's sequence."""
    label = np.zeros(len(table.names), np.int64)
    for g in table.group_names:
        index = np.flatnonzero(table.groups == g)
        label[index] = (np.arange(len(index)) % 3 != 0).astype(np.int64)
    return label


def scheme_labels(table: Table, held_out: Predictions) -> dict[str, np.ndarray]:
    rng = np.random.default_rng(SEED)
    return {
        "cnn": np.zeros(len(table.names), np.int64),
        "sgm": np.ones(len(table.names), np.int64),
        "cnn_sgm": cnn_then_sgm(table),
        "random": rng.integers(0, 2, len(table.names)),
        "perfect": (table.err_b < table.err_a).astype(np.int64),
        "predict_all": held_out.predict_all_label,
        "predstereo": held_out.predstereo_label,
    }


def table6(table: Table, held_out: Predictions) -> dict[str, dict[str, float]]:
    labels = scheme_labels(table, held_out)
    return {scheme: table.per_group(table.chosen_error(labels[scheme])) for scheme in SCHEMES}


def per_scene(table: Table, held_out: Predictions) -> dict[str, dict[str, float | int]]:
    """Held-out-scene errors per scene: who wins there, and what the predictor made of it."""
    labels = scheme_labels(table, held_out)
    out = {}
    for scene in table.scene_names:
        mask = table.scenes == scene
        row: dict[str, float | int] = {"samples": int(mask.sum()), "cnn_wins": int((table.label[mask] == 0).sum()),
                                       "sgm_wins": int((table.label[mask] == 1).sum())}
        for scheme in ("cnn", "sgm", "perfect", "predstereo"):
            row[scheme] = float(table.chosen_error(labels[scheme])[mask].mean())
        row["selection_accuracy"] = float(100 * (held_out.predstereo_label[mask] == table.label[mask]).mean())
        out[scene] = row
    return out


def selection_figures(table: Table, held_out: Predictions) -> dict[str, float | int | None]:
    return {
        "selection_accuracy": float(100 * (held_out.predstereo_label == table.label).mean()),
        "crucial_accuracy": table.crucial_accuracy(held_out.predstereo_label, CRUCIAL_MARGIN),
        "crucial_frames": int((table.gap > CRUCIAL_MARGIN).sum()),
    }


def confidence_per_scheme(table: Table, held_out: Predictions) -> dict[str, float]:
    """The confidence output's mean absolute error if the predictor's label came from each scheme of Table 6:
    the confidence tree asked about the algorithm that scheme runs, against that algorithm's real confidence."""
    out = {}
    rows = np.arange(len(table.names))
    for scheme, label in scheme_labels(table, held_out).items():
        predicted = held_out.confidence_if[rows, label]
        out[scheme] = float(np.abs(predicted - (100.0 - table.chosen_error(label))).mean())
    return out


def flag_quality(flagged: np.ndarray, deserved: np.ndarray) -> dict[str, int | float | None]:
    """How many frames `low_conf` flags, and its precision and recall (%) against the frames that deserve it."""
    hits = int((flagged & deserved).sum())
    return {"flagged": int(flagged.sum()),
            "precision": float(100 * hits / flagged.sum()) if flagged.any() else None,
            "recall": float(100 * hits / deserved.sum()) if deserved.any() else None}


def confidence_figures(table: Table, held_out: Predictions, conf_min: int = DEFAULT_CONF_MIN) -> dict:
    """The confidence output against what it claims: 100 minus the error of the algorithm actually chosen.

    `low_conf` should flag the frames where the chosen algorithm does worst;
    a frame deserves the flag when its chosen algorithm's real confidence is
    below CONF_MIN, so precision and recall are taken against that.
    """
    actual = 100.0 - table.chosen_error(held_out.predstereo_label)
    error = np.abs(held_out.predstereo_confidence - actual)
    flagged = held_out.predstereo_confidence < conf_min
    deserved = actual < conf_min
    quality = flag_quality(flagged, deserved)
    return {
        "confidence_mae": float(error.mean()),
        "confidence_mae_per_group": table.per_group(error),
        "confidence_mae_per_scheme": confidence_per_scheme(table, held_out),
        "confidence_mae_vs_best": float(np.abs(held_out.predstereo_confidence - table.confidence).mean()),
        "confidence_within_5": float(100 * (error <= 5).mean()),
        "low_conf": {
            "conf_min": conf_min,
            "flagged": quality["flagged"],
            "deserved": int(deserved.sum()),
            "precision": quality["precision"],
            "recall": quality["recall"],
            "chosen_error_flagged": float((100 - actual[flagged]).mean()) if flagged.any() else None,
            "chosen_error_unflagged": float((100 - actual[~flagged]).mean()) if (~flagged).any() else None,
        },
    }


def low_conf_sweep(table: Table, held_out: Predictions, deserved_below: int = DEFAULT_CONF_MIN) -> list[dict]:
    """Precision and recall of `low_conf` for every CONF_MIN a user might set, against one fixed truth: the
    frames whose chosen algorithm is really below `deserved_below` % confidence."""
    actual = 100.0 - table.chosen_error(held_out.predstereo_label)
    deserved = actual < deserved_below
    return [{"conf_min": conf_min, **flag_quality(held_out.predstereo_confidence < conf_min, deserved)}
            for conf_min in range(0, 101, 5)]


def feature_use(table: Table) -> dict[str, list[int]]:
    """How often each feature is tested on each sample's decision path, in a depth-5 tree on all features."""
    tree = DecisionTreeClassifier(max_depth=5, random_state=SEED).fit(table.x_all, table.label)
    paths = tree.decision_path(table.x_all).toarray().astype(bool)
    node_feature = tree.tree_.feature
    counts = {name: [] for name in ALL_FEATURES}
    for row in paths:
        used = node_feature[row]
        used = used[used >= 0]
        for index, name in enumerate(ALL_FEATURES):
            counts[name].append(int(np.count_nonzero(used == index)))
    return counts


def safety_buffer(table6_result: dict[str, dict[str, float]]) -> dict[str, dict[str, float]]:
    """Cut in the 1.8 s buffer (ms): a wrong pixel is taken as off by 3 px (KITTI's threshold), so a
    scheme with error rate p costs p * depth error of a 3-px disparity error / speed."""
    speed = SPEED_KMH / 3.6
    out = {}
    for scheme, groups in table6_result.items():
        p = groups["mean"] / 100.0
        cuts = {}
        for z in DISTANCES_M:
            d = BASELINE_M * FOCAL_PX / z
            depth_error = z - BASELINE_M * FOCAL_PX / (d + 3.0)
            cuts[str(z)] = round(1000.0 * p * depth_error / speed, 2)
        out[scheme] = cuts
    return out


def fine_tuned_split(table: Table) -> dict[str, float | None]:
    """The CNN's error on the frames its checkpoint was fine-tuned on, apart from the rest."""
    tuned = np.array([s.startswith(FINE_TUNED_PREFIX) for s in table.scenes])
    return {
        "fine_tuned_scenes": sorted(set(table.scenes[tuned].tolist())),
        "cnn_on_fine_tuned": float(table.err_a[tuned].mean()) if tuned.any() else None,
        "cnn_elsewhere": float(table.err_a[~tuned].mean()) if (~tuned).any() else None,
        "sgm_on_fine_tuned": float(table.err_b[tuned].mean()) if tuned.any() else None,
        "sgm_elsewhere": float(table.err_b[~tuned].mean()) if (~tuned).any() else None,
    }


def evaluate(table: Table) -> dict:
    if len(table.scene_names) < 3:
        raise InputError(f"held-out-scene evaluation needs at least three scenes (two to cross-validate on in each fold); "
                         f"the table has {table.scene_names}")
    by_scene = held_out_predictions(table, "scene")
    by_group = held_out_predictions(table, "group")
    t6 = table6(table, by_scene)
    t6_weather = table6(table, by_group)
    return {
        "protocol": VIEWS["scene"],
        "table3": table3(table, by_group, by_scene),
        "table6": t6,
        **selection_figures(table, by_scene),
        "crucial_margin": CRUCIAL_MARGIN,
        **confidence_figures(table, by_scene),
        "low_conf_sweep": low_conf_sweep(table, by_scene),
        "table6_unseen_weather": t6_weather,
        "unseen_weather": {**selection_figures(table, by_group), **confidence_figures(table, by_group)},
        "per_scene": per_scene(table, by_scene),
        "bounds": bounds(table, CRUCIAL_MARGIN),
        "cnn_fine_tuning": fine_tuned_split(table),
        "hyper_parameters": {"held_out_scenes": by_scene.chosen, "unseen_weather": by_group.chosen},
        "feature_use": {name: float(100 * np.mean(np.array(v) > 0)) for name, v in feature_use(table).items()},
        "safety_buffer_ms": safety_buffer(t6),
        "samples": len(table.names),
        "scenes": len(table.scene_names),
        "scene_names": table.scene_names,
        "groups": table.group_names,
    }
