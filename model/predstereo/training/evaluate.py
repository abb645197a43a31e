# SPDX-License-Identifier: Apache-2.0
"""The paper's experiments on a labelled table, measured on data the trees never saw.

Two held-out views, each nested (hyper-parameters chosen by cross-validation
over the training part's own scene families inside every fold, never on the
test fold; `held_out.py`):

* **held-out families** (leave-one-family-out, the headline): train on every
  augmentation group of the other families, test on a family never seen in
  any crop, scale, weather or sibling view. Every scene of the test family is
  out of training with it, so the `held_out_scenes` figures are these too.
  This is the paper's section 6.4 protocol (train on the augmented dataset,
  test on unseen frames) without the leak of near copies of a test frame, or
  of its place, in the training set. A table without a family column counts
  every scene as its own family.
* **unseen weather** (leave-one-augmentation-group-out): the tree never sees
  fog when it is tested on fog; harsher, and the protocol of the paper's
  Table 3.

Table 3: accuracy of six classifiers per held-out group, plus their
accuracy on held-out families. Table 6: mean 3-pixel error per group of each
scheme (the CNN alone, SGM alone, CNN then SGM for two frames, random,
perfect, PredictAll, PredStereo). PredStereo is the exported integer tree
run by the golden model, so its numbers are the hardware's. Beside them:
the same Table 6 for the paper's four features, the six with texture and
PredictAll's (`feature_sets`), a learning curve over the number of training
families, `low_conf` under both confidence objectives, and breakdowns per
scene, family and source dataset.
"""

from __future__ import annotations

import numpy as np
from sklearn.ensemble import AdaBoostClassifier
from sklearn.linear_model import LogisticRegression
from sklearn.neighbors import KNeighborsClassifier
from sklearn.neural_network import MLPClassifier
from sklearn.pipeline import make_pipeline
from sklearn.preprocessing import StandardScaler
from sklearn.svm import SVC
from sklearn.tree import DecisionTreeClassifier

from ..errors import InputError
from ..predictor import DEFAULT_CONF_MIN
from .bounds import bounds
from .breakdown import per_dataset, per_family, per_scene
from .comparisons import feature_set_results, low_conf_objectives, texture_decision
from .confidence import CONFIDENCE_OBJECTIVES, DEFAULT_OBJECTIVE
from .feature_sets import PAPER, TEXTURE, predict_all_features
from .fit import PREDICT_ALL_GRID, SEED, splits_by
from .held_out import VIEWS, WORKERS, Predictions, SetPlan, fold_of, held_out_predictions
from .learning_curve import DRAWS, learning_curve
from .table import ALL_FEATURES, Table

__all__ = ["BASELINE_M", "FOCAL_PX", "SCHEMES", "VIEWS", "WORKERS", "evaluate", "feature_use", "held_out_predictions",
           "safety_buffer"]

CRUCIAL_MARGIN = 5.0  # percentage points between the two algorithms' errors
SCHEMES = ("cnn", "sgm", "cnn_sgm", "random", "perfect", "predict_all", "predstereo")
# KITTI's camera (paper section 6.5) and the half-speedometer rule.
BASELINE_M = 0.54
FOCAL_PX = 721.0
SPEED_KMH = 70.0
BUFFER_S = 1.8
DISTANCES_M = (10, 20, 30, 40, 50)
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


def held_out_accuracy(table: Table, model: object, view: str) -> np.ndarray:
    correct = np.zeros(len(table.names))
    for train_idx, test_idx in splits_by(fold_of(table, view)):
        if len(set(table.label[train_idx].tolist())) < 2:
            guess = np.full(len(test_idx), table.label[train_idx][0])
        else:
            guess = model.fit(table.x[train_idx], table.label[train_idx]).predict(table.x[test_idx])  # type: ignore[attr-defined]
        correct[test_idx] = guess == table.label[test_idx]
    return correct


def table3(table: Table, by_group: Predictions, by_family: Predictions) -> dict[str, dict[str, float]]:
    """Accuracy per held-out augmentation group (the paper's protocol), and on held-out families (`held_out_families`;
    `held_out_scenes` is the same figure: each scene is held out with its family)."""
    out = {}
    for name, model in classifiers().items():
        out[name] = table.per_group(100 * held_out_accuracy(table, model, "group"))
        out[name]["held_out_families"] = float(100 * held_out_accuracy(table, model, "family").mean())
    out["DT"] = table.per_group(100 * (by_group.predstereo_label == table.label))
    out["DT"]["held_out_families"] = float(100 * (by_family.predstereo_label == table.label).mean())
    for row in out.values():
        row["held_out_scenes"] = row["held_out_families"]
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


def family_plans(table: Table) -> dict[str, SetPlan]:
    """The headline view fits the paper's four, the six with texture (where the table has T) and PredictAll, with
    every confidence objective for the hardware sets (the default one first)."""
    objectives = (DEFAULT_OBJECTIVE, *(o for o in CONFIDENCE_OBJECTIVES if o != DEFAULT_OBJECTIVE))
    plans = {"paper": SetPlan(PAPER, objectives)}
    if table.has_texture:
        plans["texture"] = SetPlan(TEXTURE, objectives)
    plans["predict_all"] = SetPlan(predict_all_features(table), space=PREDICT_ALL_GRID)
    return plans


def curve_sets(table: Table) -> dict[str, tuple[str, ...]]:
    return {"paper": PAPER, **({"texture": TEXTURE} if table.has_texture else {})}


def evaluate(table: Table, workers: int = WORKERS, curve_draws: int = DRAWS) -> dict:
    if len(table.family_names) < 3:
        raise InputError(f"held-out evaluation needs at least three scene families (two to cross-validate on in each fold); "
                         f"the table has {table.family_names}")
    by_family = held_out_predictions(table, "family", family_plans(table), workers)
    weather_plans = {"paper": SetPlan(PAPER, (DEFAULT_OBJECTIVE,)),
                     "predict_all": SetPlan(predict_all_features(table), space=PREDICT_ALL_GRID)}
    by_group = held_out_predictions(table, "group", weather_plans, workers)
    t6 = table6(table, by_family)
    labels = scheme_labels(table, by_family)
    return {
        "protocol": VIEWS["family"],
        "table3": table3(table, by_group, by_family),
        "table6": t6,
        **selection_figures(table, by_family),
        "crucial_margin": CRUCIAL_MARGIN,
        **confidence_figures(table, by_family),
        "confidence_objective": DEFAULT_OBJECTIVE,
        "low_conf_sweep": low_conf_sweep(table, by_family),
        "low_conf_objectives": low_conf_objectives(table, by_family),
        "feature_sets": feature_set_results(table, by_family, labels, CRUCIAL_MARGIN),
        "texture_decision": texture_decision(table, by_family),
        "learning_curve": learning_curve(table, curve_sets(table), curve_draws, workers),
        "table6_unseen_weather": table6(table, by_group),
        "unseen_weather": {**selection_figures(table, by_group), **confidence_figures(table, by_group)},
        "per_scene": per_scene(table, labels),
        "per_family": per_family(table, labels),
        "per_dataset": per_dataset(table, labels, {name: pred.label for name, pred in by_family.sets.items()}),
        "bounds": bounds(table, CRUCIAL_MARGIN),
        "cnn_fine_tuning": fine_tuned_split(table),
        "hyper_parameters": {"held_out_families": by_family.chosen, "held_out_scenes": by_family.chosen,
                             "unseen_weather": by_group.chosen},
        "feature_use": {name: float(100 * np.mean(np.array(v) > 0)) for name, v in feature_use(table).items()},
        "safety_buffer_ms": safety_buffer(t6),
        "samples": len(table.names),
        "scenes": len(table.scene_names),
        "scene_names": table.scene_names,
        "families": table.family_names,
        "groups": table.group_names,
    }
