# SPDX-License-Identifier: Apache-2.0
"""predstereo_tree_walk, the area profile's tree: random trees and boundary vectors; RTL = model = scikit-learn.

Each pass starts on a random bank while the other bank holds a different tree, which is
rewritten with random words every clock of the walk (it must not leak in); `done` must come
exactly WALK_PASS_CLOCKS after `start`, with the leaf slot and value of the model's walk.
"""

from __future__ import annotations

import cocotb
import numpy as np
import pytest
from cocotb.triggers import FallingEdge
from predstereo.runners.cocotb_runner import SIMULATORS
from predstereo.tb.common import bench_params, pack, start_clock_and_reset
from predstereo.tb.randtree import arbitrary_tree, boundary_vectors, bus_slots, fitted_pair, with_texture_slots
from predstereo.tb.stimulus import bench_rng
from predstereo.tb.support import run
from predstereo.timing import WALK_PASS_CLOCKS
from predstereo.tree import CompleteTree
from predstereo.treefiles import node_words

TREES_PER_KIND = 10


SCRAMBLE_TREES = 8  # arbitrary trees the other bank cycles through while a walk runs


def packed(tree: CompleteTree) -> tuple[int, int]:
    return pack(node_words(tree), 23), pack(list(tree.leaf_value), 8)


def put(dut: object, bank: int, words: tuple[int, int]) -> None:
    getattr(dut, f"nodes_{bank}").value, getattr(dut, f"leaves_{bank}").value = words


async def check_tree(dut: object, tree: CompleteTree, x: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """Walk every row of x (4 features and the label) on `tree` in a random bank while the
    other bank changes every clock; return the leaf values."""
    words = packed(tree)
    scramble = [packed(arbitrary_tree(rng, 255)) for _ in range(SCRAMBLE_TREES)]
    values = []
    for row in x:
        bank = int(rng.integers(0, 2))
        put(dut, bank, words)
        put(dut, 1 - bank, scramble[int(rng.integers(0, SCRAMBLE_TREES))])
        dut.features.value = pack([row[c] if c < len(row) else 0 for c in bus_slots(features())], 20)
        dut.label.value = int(row[4])
        dut.bank.value = bank
        dut.start.value = 1
        await FallingEdge(dut.clk)
        dut.start.value = 0
        dut.bank.value = 1 - bank  # the bank input counts at start only
        for clock in range(1, WALK_PASS_CLOCKS):
            assert int(dut.done.value) == 0, f"done {WALK_PASS_CLOCKS - clock + 1} clocks early"
            put(dut, 1 - bank, scramble[(clock + len(values)) % SCRAMBLE_TREES])
            await FallingEdge(dut.clk)
        assert int(dut.done.value) == 1, f"no done {WALK_PASS_CLOCKS} clocks after start"
        want = int(tree.leaf_index((row if features() == 6 else row[:5])[None, :])[0])
        assert int(dut.leaf_index.value) == want, f"row {list(row)}: leaf {int(dut.leaf_index.value)}, model {want}"
        assert int(dut.leaf_value.value) == int(tree.leaf_value[want])
        values.append(int(dut.leaf_value.value))
    return np.array(values)


def features() -> int:
    """The tree's FEATURES: 4, or 6 with T_L and T_R as slots 5 and 6 (a TEXTURE = 1 build)."""
    return int(bench_params().get("FEATURES", 4))


@cocotb.test(timeout_time=500, timeout_unit="ms")
async def sklearn_trees(dut: object) -> None:
    rng, seed = bench_rng(53)
    dut._log.info("seed %d", seed)
    await start_clock_and_reset(dut)
    for _ in range(TREES_PER_KIND):
        pair, sel, conf, x = fitted_pair(rng)
        probe = np.column_stack([x[:30], np.zeros(30, np.int64)])
        probe = np.concatenate([probe, boundary_vectors(pair.selection, probe, with_label=False)])
        labels = await check_tree(dut, pair.selection, probe, rng)
        assert np.array_equal(labels, sel.predict(probe[:, :4])), "selection tree differs from scikit-learn"
        conf_probe = np.column_stack([probe[:, :4], labels])
        conf_probe = np.concatenate([conf_probe, boundary_vectors(pair.confidence, conf_probe)])
        confidences = await check_tree(dut, pair.confidence, conf_probe, rng)
        assert np.array_equal(confidences, np.floor(conf.predict(conf_probe) + 0.5).astype(int))


@cocotb.test(timeout_time=500, timeout_unit="ms")
async def arbitrary_register_contents(dut: object) -> None:
    """Any node word, features 5..7 included (they read 0), and the label as feature 4."""
    rng, _ = bench_rng(54)
    await start_clock_and_reset(dut)
    for _ in range(TREES_PER_KIND):
        tree = arbitrary_tree(rng, 255)
        x = np.column_stack([rng.integers(0, 1 << 20, (40, 4)), rng.integers(0, 2, 40)])
        x = np.concatenate([x, boundary_vectors(tree, x), np.zeros((1, 5), np.int64), np.full((1, 5), (1 << 20) - 1)])
        x[:, 4] &= 1
        x = with_texture_slots(tree, x, rng)  # a FEATURES = 4 tree must read slots 5 and 6 as 0
        await check_tree(dut, tree, x, rng)


@pytest.mark.parametrize("sim", SIMULATORS)
def test_tree_walk(sim: str) -> None:
    run("predstereo_tree_walk", __file__, sim)


def test_tree_walk_texture_slots() -> None:
    """FEATURES = 6 (a TEXTURE = 1 build): slots 5 and 6 read T_L and T_R; 7 still reads 0."""
    run("predstereo_tree_walk", __file__, "verilator", {"FEATURES": 6}, testcase=["arbitrary_register_contents"])
