# SPDX-License-Identifier: Apache-2.0
"""The predictor's two passes, as the hardware runs them, vectorised over frames.

Both passes read the same 8-slot vector [B_L, K_L, B_R, K_R, label, T_L, T_R, 0]
(SPEC sections 3 and 8): the selection pass with slot 4 at 0, the confidence
pass with the label the selection pass gave. A tree of the paper's four
features never reads slots 5 and 6, so it decides the same in either build.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .constants import HARDWARE_SLOTS, LABEL_NAME
from .tree import FEATURE_SLOTS
from .treefiles import TreePair

DEFAULT_CONF_MIN = 50
ALGORITHMS = ("CNN", "SGM")  # label 0 = algorithm A, 1 = algorithm B (SPEC section 4)
TEXTURE_SLOTS = (HARDWARE_SLOTS["T_L"], HARDWARE_SLOTS["T_R"])


@dataclass(frozen=True)
class Prediction:
    label: np.ndarray
    confidence: np.ndarray
    low_conf: np.ndarray
    sel_leaf: np.ndarray
    conf_leaf: np.ndarray


def feature_slots(features: np.ndarray, texture: np.ndarray | None = None, label: np.ndarray | None = None) -> np.ndarray:
    """(n, 8) hardware vectors from rows (B_L, K_L, B_R, K_R), rows (T_L, T_R) (default 0) and the label (default 0)."""
    x = np.atleast_2d(np.asarray(features, np.int64))
    slots = np.zeros((x.shape[0], FEATURE_SLOTS), np.int64)
    slots[:, :4] = x[:, :4]
    if texture is not None:
        slots[:, list(TEXTURE_SLOTS)] = np.atleast_2d(np.asarray(texture, np.int64))
    if label is not None:
        slots[:, HARDWARE_SLOTS[LABEL_NAME]] = label
    return slots


def predict(pair: TreePair, features: np.ndarray, conf_min: int = DEFAULT_CONF_MIN, texture: np.ndarray | None = None) -> Prediction:
    """Label and confidence of each row (B_L, K_L, B_R, K_R) of `features`, with each row (T_L, T_R) of `texture`
    (0 when not given, as in a TEXTURE = 0 build)."""
    selection_input = feature_slots(features, texture)
    sel_leaf = pair.selection.leaf_index(selection_input)
    label = pair.selection.leaf_value[sel_leaf] & 1
    conf_leaf = pair.confidence.leaf_index(feature_slots(features, texture, label))
    confidence = pair.confidence.leaf_value[conf_leaf]
    return Prediction(label, confidence, confidence < conf_min, sel_leaf, conf_leaf)


def needs_texture(pair: TreePair) -> bool:
    """Whether either bank tests T_L or T_R anywhere (such trees need a TEXTURE = 1 build)."""
    return any(bool(np.isin(bank.node_feature, TEXTURE_SLOTS).any()) for bank in (pair.selection, pair.confidence))
