# SPDX-License-Identifier: Apache-2.0
"""Side-by-side results of the feature sets and of the confidence objectives, on one set of held-out folds."""

from __future__ import annotations

import numpy as np

from ..predictor import DEFAULT_CONF_MIN
from .feature_sets import PAPER, TEXTURE, missing_texture_reason, predict_all_features
from .held_out import Predictions
from .table import Table

BASE_SCHEMES = ("cnn", "sgm", "cnn_sgm", "random", "perfect")


def gap_closed(better_single: float, predictor: float, perfect: float) -> float | None:
    """(better single algorithm - predictor) / (better single - perfect): 1 is perfect, 0 no better than one algorithm."""
    return (better_single - predictor) / (better_single - perfect) if better_single > perfect else None


def set_result(table: Table, base: dict[str, np.ndarray], label: np.ndarray, crucial_margin: float) -> dict:
    t6 = {scheme: table.per_group(table.chosen_error(base[scheme])) for scheme in BASE_SCHEMES}
    t6["predictor"] = table.per_group(table.chosen_error(label))
    better = min(t6["cnn"]["mean"], t6["sgm"]["mean"])
    return {
        "available": True,
        "table6": t6,
        "selection_accuracy": float(100 * (label == table.label).mean()),
        "crucial_accuracy": table.crucial_accuracy(label, crucial_margin),
        "gap_closed": gap_closed(better, t6["predictor"]["mean"], t6["perfect"]["mean"]),
    }


def feature_set_results(table: Table, held_out: Predictions, base: dict[str, np.ndarray], crucial_margin: float) -> dict:
    """Table 6 for the paper's four features, the six with texture, and PredictAll's every feature (floats; no hardware)."""
    out = {}
    for name, features in (("paper", PAPER), ("texture", TEXTURE), ("predict_all", predict_all_features(table))):
        if name in held_out.sets:
            out[name] = {"features": list(features), **set_result(table, base, held_out.sets[name].label, crucial_margin)}
        else:
            out[name] = {"features": list(features), "available": False, "reason": missing_texture_reason(table)}
    return out


def flag_figures(table: Table, label: np.ndarray, confidence: np.ndarray, conf_min: int) -> dict:
    actual = 100.0 - table.chosen_error(label)
    flagged, deserved = confidence < conf_min, actual < conf_min
    hits = int((flagged & deserved).sum())
    return {
        "confidence_mae": float(np.abs(confidence - actual).mean()),
        "flagged": int(flagged.sum()),
        "deserved": int(deserved.sum()),
        "precision": float(100 * hits / flagged.sum()) if flagged.any() else None,
        "recall": float(100 * hits / deserved.sum()) if deserved.any() else None,
    }


def low_conf_objectives(table: Table, held_out: Predictions, conf_min: int = DEFAULT_CONF_MIN) -> dict:
    """Per hardware feature set and confidence objective: the confidence error and `low_conf` precision and recall."""
    return {name: {objective: flag_figures(table, pred.label, pred.confidence[objective], conf_min) for objective in pred.confidence}
            for name, pred in held_out.sets.items() if pred.confidence}


def family_means(table: Table, label: np.ndarray) -> np.ndarray:
    """The held-out mean 3-pixel error of each scene family (in `table.family_names` order) under `label`."""
    error = table.chosen_error(label)
    return np.array([error[table.families == family].mean() for family in table.family_names])


def texture_decision(table: Table, held_out: Predictions) -> dict:
    """Whether the six-feature tree beats the paper's four on held-out families by more than the standard error.

    Each family counts once (its mean error), and the two sets are compared family by family, so the standard
    error is that of the paired difference across families: the rule issue 30 sets for making TEXTURE = 1 the
    default."""
    if not {"paper", "texture"} <= set(held_out.sets):
        return {"available": False, "reason": missing_texture_reason(table)}
    paper, texture = (family_means(table, held_out.sets[name].label) for name in ("paper", "texture"))
    gain = paper - texture
    stderr = float(gain.std(ddof=1) / np.sqrt(len(gain))) if len(gain) > 1 else None
    return {
        "available": True,
        "families": len(gain),
        "paper_family_mean": float(paper.mean()),
        "texture_family_mean": float(texture.mean()),
        "gain": float(gain.mean()),
        "gain_stderr": stderr,
        "families_better": int((gain > 0).sum()),
        "families_worse": int((gain < 0).sum()),
        "texture_better": bool(stderr is not None and gain.mean() > stderr),
    }
