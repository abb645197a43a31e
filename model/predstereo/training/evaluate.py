"""The paper's experiments on a labelled table, all leave-one-group-out.

Table 3: accuracy of six classifiers per held-out group. Table 6: mean
3-pixel error per group of each scheme (the CNN alone, SGM alone, CNN then
SGM for two frames, random, perfect, PredictAll, PredStereo). PredStereo is
the exported integer tree run by the golden model, so its numbers are the
hardware's. Plus selection accuracy on crucial frames, the confidence
predictor's error, feature use on decision paths, and the safety buffer.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from sklearn.ensemble import AdaBoostClassifier
from sklearn.linear_model import LogisticRegression
from sklearn.neighbors import KNeighborsClassifier
from sklearn.neural_network import MLPClassifier
from sklearn.pipeline import make_pipeline
from sklearn.preprocessing import StandardScaler
from sklearn.svm import SVC
from sklearn.tree import DecisionTreeClassifier

from ..export import confidence_tree, selection_tree
from ..predictor import predict
from ..treefiles import TreePair
from .fit import SEED, choose_confidence, choose_selection, confidence_inputs, confidence_model, logo_splits, selection_model
from .table import ALL_FEATURES, Table

CRUCIAL_MARGIN = 5.0  # percentage points between the two algorithms' errors
SCHEMES = ("cnn", "sgm", "cnn_sgm", "random", "perfect", "predict_all", "predstereo")
# KITTI's camera (paper section 6.5) and the half-speedometer rule.
BASELINE_M = 0.54
FOCAL_PX = 721.0
SPEED_KMH = 70.0
BUFFER_S = 1.8
DISTANCES_M = (10, 20, 30, 40, 50)


def classifiers() -> dict[str, object]:
    return {
        "MLP": make_pipeline(StandardScaler(), MLPClassifier(hidden_layer_sizes=(16, 16), max_iter=2000, random_state=SEED)),
        "SVM": make_pipeline(StandardScaler(), SVC(C=1.0, gamma="scale", random_state=SEED)),
        "KNN": make_pipeline(StandardScaler(), KNeighborsClassifier(n_neighbors=5)),
        "LR": make_pipeline(StandardScaler(), LogisticRegression(max_iter=2000)),
        "AdaBoost": AdaBoostClassifier(n_estimators=50, random_state=SEED),
    }


def per_group(table: Table, values: np.ndarray) -> dict[str, float]:
    out = {g: float(values[table.groups == g].mean()) for g in table.group_names}
    out["mean"] = float(np.mean([out[g] for g in table.group_names]))
    return out


@dataclass
class Predictions:
    predstereo_label: np.ndarray
    predstereo_confidence: np.ndarray
    predict_all_label: np.ndarray


def held_out_predictions(table: Table) -> Predictions:
    """For each group: choose hyper-parameters and fit on the other groups, predict the held-out one."""
    n = len(table.names)
    label, confidence, label_all = np.zeros(n, np.int64), np.zeros(n, np.int64), np.zeros(n, np.int64)
    for train_idx, test_idx in logo_splits(table):
        train = subset(table, train_idx)
        sel_params, _ = choose_selection(train) if len(train.group_names) > 1 else ({"max_depth": 5}, 0.0)
        conf_params, _ = choose_confidence(train) if len(train.group_names) > 1 else ({"max_depth": 5}, 0.0)
        sel = selection_model(sel_params).fit(train.x, train.label)
        conf = confidence_model(conf_params).fit(confidence_inputs(train.x, train.label), train.confidence)
        trees = TreePair(selection_tree(sel), confidence_tree(conf))
        got = predict(trees, table.x[test_idx])
        label[test_idx], confidence[test_idx] = got.label, got.confidence
        everything = DecisionTreeClassifier(max_depth=5, random_state=SEED).fit(train.x_all, train.label)
        label_all[test_idx] = everything.predict(table.x_all[test_idx])
    return Predictions(label, confidence, label_all)


def subset(table: Table, index: np.ndarray) -> Table:
    return Table([table.names[i] for i in index], table.groups[index], table.x[index], table.x_all[index], table.err_a[index],
                 table.err_b[index], table.label[index], table.confidence[index], table.digest)


def table3(table: Table) -> dict[str, dict[str, float]]:
    out = {}
    splits = logo_splits(table)
    for name, model in classifiers().items():
        correct = np.zeros(len(table.names))
        for train_idx, test_idx in splits:
            if len(set(table.label[train_idx].tolist())) < 2:
                guess = np.full(len(test_idx), table.label[train_idx][0])
            else:
                guess = model.fit(table.x[train_idx], table.label[train_idx]).predict(table.x[test_idx])
            correct[test_idx] = guess == table.label[test_idx]
        out[name] = per_group(table, 100 * correct)
    return out


def chosen_error(table: Table, label: np.ndarray) -> np.ndarray:
    return np.where(label == 1, table.err_b, table.err_a)


def cnn_then_sgm(table: Table) -> np.ndarray:
    """The CNN on the first frame of every three, SGM on the next two, within each group's sequence."""
    label = np.zeros(len(table.names), np.int64)
    for g in table.group_names:
        index = np.flatnonzero(table.groups == g)
        label[index] = (np.arange(len(index)) % 3 != 0).astype(np.int64)
    return label


def table6(table: Table, held_out: Predictions) -> dict[str, dict[str, float]]:
    rng = np.random.default_rng(SEED)
    labels = {
        "cnn": np.zeros(len(table.names), np.int64),
        "sgm": np.ones(len(table.names), np.int64),
        "cnn_sgm": cnn_then_sgm(table),
        "random": rng.integers(0, 2, len(table.names)),
        "perfect": (table.err_b < table.err_a).astype(np.int64),
        "predict_all": held_out.predict_all_label,
        "predstereo": held_out.predstereo_label,
    }
    return {scheme: per_group(table, chosen_error(table, labels[scheme])) for scheme in SCHEMES}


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


def evaluate(table: Table) -> dict:
    held_out = held_out_predictions(table)
    t6 = table6(table, held_out)
    correct = held_out.predstereo_label == table.label
    crucial = np.abs(table.err_a - table.err_b) > CRUCIAL_MARGIN
    chosen = chosen_error(table, held_out.predstereo_label)
    conf_target = 100.0 - chosen
    conf_error = np.abs(held_out.predstereo_confidence - table.confidence)
    t3 = table3(table)
    t3["DT"] = per_group(table, 100 * correct.astype(float))
    return {
        "table3": t3,
        "table6": t6,
        "selection_accuracy": float(100 * correct.mean()),
        "crucial_accuracy": float(100 * correct[crucial].mean()) if crucial.any() else None,
        "crucial_margin": CRUCIAL_MARGIN,
        "crucial_frames": int(crucial.sum()),
        "confidence_mae": float(conf_error.mean()),
        "confidence_within_5": float(100 * (conf_error <= 5).mean()),
        "confidence_mae_vs_chosen": float(np.abs(held_out.predstereo_confidence - conf_target).mean()),
        "feature_use": {name: float(100 * np.mean(np.array(v) > 0)) for name, v in feature_use(table).items()},
        "safety_buffer_ms": safety_buffer(t6),
        "samples": len(table.names),
        "groups": table.group_names,
    }
