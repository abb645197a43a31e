# SPDX-License-Identifier: Apache-2.0
"""predstereo_tree: random trees and boundary vectors; RTL = model = scikit-learn.

The tree is a pipeline with two banks, 9 stages at its default PIPE_MASK and one fewer for each
multiplexer level the mask leaves out: each check loads one tree into one bank (the other bank
holds a different tree, which must not leak in), then streams one feature vector a clock and reads
each leaf a clock less after its label than after its features.
"""

from __future__ import annotations

import cocotb
import numpy as np
import pytest
from cocotb.triggers import FallingEdge
from predstereo.tb.common import bench_params, pack, start_clock_and_reset
from predstereo.tb.randtree import arbitrary_tree, boundary_vectors, bus_slots, fitted_pair, with_texture_slots
from predstereo.tb.stimulus import bench_rng
from predstereo.tb.support import ICARUS_SLOW, run
from predstereo.timing import DECISION_PIPE, decision_tree_latency
from predstereo.tree import CompleteTree
from predstereo.treefiles import node_words

TREES_PER_KIND = 12
# Masks beside the default: every other level registered, and none (the multiplexers a wire).
MASKS = (0x15, 0x00)


def features_to_leaf() -> int:
    """Features presented in clock c come out in clock c + this (their register copies, then the
    operand and comparator stages and each registered level); the label, read a stage later,
    one clock less after it."""
    return decision_tree_latency(int(bench_params().get("PIPE_MASK", DECISION_PIPE)))


async def load(dut: object, tree: CompleteTree, bank: int, other: CompleteTree) -> None:
    """Put `tree` in `bank` and `other` in the other bank, and capture `bank`."""
    for b, t in ((bank, tree), (1 - bank, other)):
        getattr(dut, f"nodes_{b}").value = pack(node_words(t), 23)
        getattr(dut, f"leaves_{b}").value = pack(list(t.leaf_value), 8)
    dut.bank.value = bank
    dut.load.value = 1
    await FallingEdge(dut.clk)
    dut.load.value = 0
    # The tree registers `load` first and captures the bank a clock later.
    await FallingEdge(dut.clk)
    # The captured bank must hold whatever the inputs do afterwards.
    for b in (0, 1):
        getattr(dut, f"nodes_{b}").value = pack(node_words(other), 23)
        getattr(dut, f"leaves_{b}").value = pack(list(other.leaf_value), 8)


def features() -> int:
    """The tree's FEATURES: 4, or 6 with T_L and T_R as slots 5 and 6 (a TEXTURE = 1 build)."""
    return int(bench_params().get("FEATURES", 4))


async def check_tree(dut: object, tree: CompleteTree, x: np.ndarray, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """Load one tree into a random bank and stream every row of x (slots 0..4: 4 features and the label, and
    5, 6 if given); return the RTL's leaves."""
    other = arbitrary_tree(rng, 255)
    await load(dut, tree, int(rng.integers(0, 2)), other)
    index, value = [], []
    latency = features_to_leaf()
    label_lead = 1
    for clock in range(len(x) + latency):
        if clock < len(x):
            dut.features.value = pack([x[clock, c] if c < x.shape[1] else 0 for c in bus_slots(features())], 20)
        if 0 <= clock - label_lead < len(x):
            dut.label.value = int(x[clock - label_lead, 4])
        if clock >= latency:
            index.append(int(dut.leaf_index.value))
            value.append(int(dut.leaf_value.value))
        await FallingEdge(dut.clk)
    got_index, got_value = np.array(index), np.array(value)
    want = tree.leaf_index(x if features() == 6 else x[:, :5])
    assert np.array_equal(got_index, want), f"leaf slots differ at rows {np.flatnonzero(got_index != want)[:5]}"
    assert np.array_equal(got_value, tree.leaf_value[want])
    return got_index, got_value


@cocotb.test(timeout_time=500, timeout_unit="ms")
async def sklearn_trees(dut: object) -> None:
    rng, seed = bench_rng(51)
    dut._log.info("seed %d", seed)
    await start_clock_and_reset(dut)
    for _ in range(TREES_PER_KIND):
        pair, sel, conf, x = fitted_pair(rng)
        probe = np.column_stack([x[:60], np.zeros(60, np.int64)])
        probe = np.concatenate([probe, boundary_vectors(pair.selection, probe, with_label=False)])
        _, labels = await check_tree(dut, pair.selection, probe, rng)
        assert np.array_equal(labels, sel.predict(probe[:, :4])), "selection tree differs from scikit-learn"
        conf_probe = np.column_stack([probe[:, :4], labels])
        conf_probe = np.concatenate([conf_probe, boundary_vectors(pair.confidence, conf_probe)])
        _, confidences = await check_tree(dut, pair.confidence, conf_probe, rng)
        assert np.array_equal(confidences, np.floor(conf.predict(conf_probe) + 0.5).astype(int))


@cocotb.test(timeout_time=500, timeout_unit="ms")
async def arbitrary_register_contents(dut: object) -> None:
    rng, _ = bench_rng(52)
    await start_clock_and_reset(dut)
    for _ in range(TREES_PER_KIND):
        tree = arbitrary_tree(rng, 255)
        x = np.column_stack([rng.integers(0, 1 << 20, (80, 4)), rng.integers(0, 2, 80)])
        x = np.concatenate([x, boundary_vectors(tree, x), np.zeros((1, 5), np.int64), np.full((1, 5), (1 << 20) - 1)])
        x[:, 4] &= 1
        x = with_texture_slots(tree, x, rng)  # a FEATURES = 4 tree must read slots 5 and 6 as 0
        await check_tree(dut, tree, x, rng)


# Icarus in make test-all: the tree is also proven against the walk (formal/tree.sby).
@pytest.mark.parametrize("sim", ICARUS_SLOW)
def test_tree(sim: str) -> None:
    run("predstereo_tree", __file__, sim)


def test_tree_texture_slots() -> None:
    """FEATURES = 6 (a TEXTURE = 1 build): slots 5 and 6 read T_L and T_R."""
    run("predstereo_tree", __file__, "verilator", {"FEATURES": 6}, testcase=["arbitrary_register_contents"])


@pytest.mark.parametrize("mask", MASKS, ids=[f"pipe{m:02x}" for m in MASKS])
def test_tree_pipe_mask(mask: int) -> None:
    run("predstereo_tree", __file__, "verilator", {"PIPE_MASK": mask})
