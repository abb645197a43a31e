# SPDX-License-Identifier: Apache-2.0
"""A model of the register file's configuration: what a write does to the trees and CONF_MIN."""

from __future__ import annotations

from dataclasses import dataclass

from . import regmap
from .predictor import DEFAULT_CONF_MIN
from .tree import THRESHOLD_WIDTH, CompleteTree
from .treefiles import TreePair


@dataclass
class RegisterModel:
    trees: TreePair
    conf_min: int = DEFAULT_CONF_MIN

    @classmethod
    def at_reset(cls, trees: TreePair) -> RegisterModel:
        copy = TreePair(*(CompleteTree(t.node_feature.copy(), t.node_threshold.copy(), t.leaf_value.copy())
                          for t in (trees.selection, trees.confidence)))
        return cls(copy)

    def snapshot(self) -> RegisterModel:
        return RegisterModel.at_reset(self.trees).with_conf_min(self.conf_min)

    def with_conf_min(self, value: int) -> RegisterModel:
        self.conf_min = value
        return self

    def write(self, address: int, data: int) -> None:
        node_mask = (1 << THRESHOLD_WIDTH) - 1
        for base_node, base_leaf, tree, leaf_mask in ((regmap.SEL_NODE, regmap.SEL_LEAF, self.trees.selection, 1),
                                                      (regmap.CONF_NODE, regmap.CONF_LEAF, self.trees.confidence, 0xFF)):
            if base_node <= address < base_node + 31 * 4 and address % 4 == 0:
                slot = (address - base_node) // 4
                tree.node_feature[slot] = (data >> THRESHOLD_WIDTH) & 7
                tree.node_threshold[slot] = data & node_mask
            if base_leaf <= address < base_leaf + 32 * 4 and address % 4 == 0:
                tree.leaf_value[(address - base_leaf) // 4] = data & leaf_mask
        if address == regmap.CONF_MIN:
            self.conf_min = data & 0xFF


