# SPDX-License-Identifier: Apache-2.0
"""Nested held-out predictions: every frame predicted by trees that never saw its fold.

A fold is a scene family (the headline), a scene, or an augmentation group
(unseen weather). Inside each outer training part the hyper-parameters are
chosen by cross-validation over its own families (`fit.py`), the trees are
fitted, exported to the integer registers and run by the golden model on the
held-out part, so the numbers are the hardware's. Several feature sets and
confidence objectives share the same folds.
"""

from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np
from joblib import Parallel, delayed

from ..export import confidence_features_for, confidence_tree, selection_tree
from ..predictor import feature_slots, predict
from ..tree import LEAF_SLOTS, NODE_SLOTS, CompleteTree
from ..treefiles import TreePair
from .confidence import DEFAULT_OBJECTIVE
from .fit import PREDICT_ALL_GRID, choose_confidence, choose_selection, fit_confidence, fit_selection, splits_by
from .table import Table

# Outer folds run side by side, one per core (the results do not depend on it).
WORKERS = min(2, os.cpu_count() or 1)
VIEWS = {"family": "held-out scene families (leave-one-family-out)", "scene": "held-out scenes (leave-one-scene-out)",
         "group": "unseen weather (leave-one-augmentation-group-out)"}


@dataclass(frozen=True)
class SetPlan:
    """A feature set to fit in every fold; `objectives` are the confidence trees to fit with it (none for a set
    the hardware cannot run, such as PredictAll's floats)."""

    features: tuple[str, ...]
    objectives: tuple[str, ...] = ()
    space: dict | None = None  # the selection grid (default: SELECTION_GRID)


@dataclass
class SetPredictions:
    label: np.ndarray
    confidence: dict[str, np.ndarray]     # objective -> the hardware's confidence in the label it chose
    confidence_if: dict[str, np.ndarray]  # objective -> (n, 2): its confidence if the label were 0 (the CNN) and 1 (SGM)


@dataclass
class Predictions:
    sets: dict[str, SetPredictions]
    chosen: list[dict]  # the hyper-parameters each outer fold chose
    objective: str = DEFAULT_OBJECTIVE  # the confidence objective of the headline figures

    @property
    def predstereo_label(self) -> np.ndarray:
        return self.sets["paper"].label

    @property
    def predstereo_confidence(self) -> np.ndarray:
        return self.sets["paper"].confidence[self.objective]

    @property
    def predict_all_label(self) -> np.ndarray:
        return self.sets["predict_all"].label

    @property
    def confidence_if(self) -> np.ndarray:
        return self.sets["paper"].confidence_if[self.objective]


def fold_of(table: Table, view: str) -> np.ndarray:
    if view == "family":
        return table.families  # type: ignore[return-value]
    if view == "scene":
        return table.scenes
    if view == "group":
        return table.groups
    raise ValueError(f"unknown held-out view {view!r}")


def constant_selection(label: int) -> CompleteTree:
    """The selection bank of a training part that only ever saw one winner."""
    return CompleteTree(np.zeros(NODE_SLOTS, np.int64), np.zeros(NODE_SLOTS, np.int64), np.full(LEAF_SLOTS, label, np.int64))


def hardware_fold(train: Table, test: Table, plan: SetPlan) -> tuple[np.ndarray, dict, dict, dict]:
    """A hardware feature set on one fold: labels, confidences per objective, and the hyper-parameters chosen."""
    sel_params, _ = choose_selection(train, plan.features, plan.space)
    if len(set(train.label.tolist())) < 2:
        selection = constant_selection(int(train.label[0]))
    else:
        selection = selection_tree(fit_selection(train, sel_params, plan.features), features=plan.features)
    texture = test.texture if test.has_texture else None
    label = selection.evaluate(feature_slots(test.x, texture)) & 1
    confidence, confidence_if, conf_params = {}, {}, {}
    for objective in plan.objectives:
        params, _ = choose_confidence(train, plan.features, objective, sel_params)
        bank = confidence_tree(fit_confidence(train, params, plan.features), features=confidence_features_for(plan.features))
        got = predict(TreePair(selection, bank), test.x, texture=texture)
        confidence[objective] = got.confidence
        n = len(test.names)
        confidence_if[objective] = np.column_stack([bank.evaluate(feature_slots(test.x, texture, np.full(n, value)))
                                                    for value in (0, 1)])
        conf_params[objective] = params
    return label, confidence, confidence_if, {"selection": sel_params, "confidence": conf_params}


def fold_predictions(table: Table, train_idx: np.ndarray, test_idx: np.ndarray, plans: dict[str, SetPlan]) -> tuple[dict, dict]:
    """One outer fold: every set fitted on the training part only (nested), predicting the test part."""
    train, test = table.subset(train_idx), table.subset(test_idx)
    out, params = {}, {}
    for name, plan in plans.items():
        if plan.objectives:
            label, confidence, confidence_if, chosen = hardware_fold(train, test, plan)
        else:
            sel_params, _ = choose_selection(train, plan.features, plan.space)
            label = fit_selection(train, sel_params, plan.features).predict(test.matrix(plan.features))
            confidence, confidence_if, chosen = {}, {}, {"selection": sel_params}
        out[name] = (np.asarray(label, np.int64), confidence, confidence_if)
        params[name] = chosen
    return out, params


def fold_record(held_out: str, scenes: list[str], params: dict, objective: str) -> dict:
    """What a fold chose; `selection`, `confidence` and `predict_all` are the paper set's and PredictAll's, as before."""
    record: dict = {"held_out": held_out, "scenes": scenes}
    if "paper" in params:
        record["selection"] = params["paper"]["selection"]
        record["confidence"] = params["paper"]["confidence"].get(objective)
    if "predict_all" in params:
        record["predict_all"] = params["predict_all"]["selection"]
    record["sets"] = params
    return record


def held_out_predictions(table: Table, view: str, plans: dict[str, SetPlan] | None = None, workers: int = WORKERS,
                         objective: str = DEFAULT_OBJECTIVE) -> Predictions:
    """Every sample predicted, per feature set, by trees that never saw its fold."""
    if plans is None:
        from .feature_sets import PAPER, predict_all_features

        plans = {"paper": SetPlan(PAPER, (objective,)), "predict_all": SetPlan(predict_all_features(table), space=PREDICT_ALL_GRID)}
    folds = fold_of(table, view)
    splits = splits_by(folds)
    if workers > 1:
        results = Parallel(n_jobs=workers)(delayed(fold_predictions)(table, tr, te, plans) for tr, te in splits)
    else:
        results = [fold_predictions(table, tr, te, plans) for tr, te in splits]
    n = len(table.names)
    sets = {name: SetPredictions(np.zeros(n, np.int64), {o: np.zeros(n, np.int64) for o in plan.objectives},
                                 {o: np.zeros((n, 2), np.int64) for o in plan.objectives}) for name, plan in plans.items()}
    chosen = []
    for (_, test_idx), (fold, params) in zip(splits, results, strict=True):
        for name, (label, confidence, confidence_if) in fold.items():
            sets[name].label[test_idx] = label
            for o in confidence:
                sets[name].confidence[o][test_idx] = confidence[o]
                sets[name].confidence_if[o][test_idx] = confidence_if[o]
        chosen.append(fold_record(str(folds[test_idx][0]), sorted(set(table.scenes[test_idx].tolist())), params, objective))
    return Predictions(sets, chosen, objective)
