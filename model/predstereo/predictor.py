# SPDX-License-Identifier: Apache-2.0
"""The predictor's two passes, as the hardware runs them, vectorised over frames."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .treefiles import TreePair

DEFAULT_CONF_MIN = 50
ALGORITHMS = ("CNN", "SGM")  # label 0 = algorithm A, 1 = algorithm B (SPEC section 4)


@dataclass(frozen=True)
class Prediction:
    label: np.ndarray
    confidence: np.ndarray
    low_conf: np.ndarray
    sel_leaf: np.ndarray
    conf_leaf: np.ndarray


def predict(pair: TreePair, features: np.ndarray, conf_min: int = DEFAULT_CONF_MIN) -> Prediction:
    """Label and confidence of each row (B_L, K_L, B_R, K_R) of `features`."""
    x = np.atleast_2d(np.asarray(features, np.int64))
    sel_leaf = pair.selection.leaf_index(x)
    label = pair.selection.leaf_value[sel_leaf] & 1
    conf_leaf = pair.confidence.leaf_index(np.column_stack([x[:, :4], label]))
    confidence = pair.confidence.leaf_value[conf_leaf]
    return Prediction(label, confidence, confidence < conf_min, sel_leaf, conf_leaf)
