# SPDX-License-Identifier: Apache-2.0
"""predstereo_predictor, both tree forms: the two passes on random banks against the golden
model's predict() (label, confidence, low_conf), with CONF_MIN on both sides of the confidence.

`valid` must come exactly the predictor's latency after `start` (predstereo.timing, from
the RTL's constants), with `busy` high until then.
"""

from __future__ import annotations

import cocotb
import pytest
from cocotb.triggers import FallingEdge
from predstereo.predictor import predict
from predstereo.tb.common import bench_params, pack, start_clock_and_reset
from predstereo.tb.randtree import arbitrary_tree, fitted_pair
from predstereo.tb.stimulus import bench_rng
from predstereo.tb.support import run
from predstereo.timing import predictor_clocks
from predstereo.treefiles import TreePair, node_words


def load(dut: object, pair: TreePair, conf_min: int) -> None:
    dut.sel_nodes.value = pack(node_words(pair.selection), 23)
    dut.sel_leaves.value = pack([v & 1 for v in pair.selection.leaf_value], 1)
    dut.conf_nodes.value = pack(node_words(pair.confidence), 23)
    dut.conf_leaves.value = pack(list(pair.confidence.leaf_value), 8)
    dut.conf_min.value = conf_min


@cocotb.test(timeout_time=200, timeout_unit="ms")
async def passes_match(dut: object) -> None:
    rng, seed = bench_rng(62)
    dut._log.info("seed %d", seed)
    latency = predictor_clocks(str(bench_params().get("TREE", "PARALLEL")))
    dut.start.value = 0
    await start_clock_and_reset(dut)
    for index in range(20):  # 10 fitted pairs and 10 arbitrary ones, 8 rows each
        if index % 2:
            pair, _, _, x = fitted_pair(rng)
            x = x[rng.integers(0, len(x), 8)]
        else:
            pair = TreePair(arbitrary_tree(rng, 1), arbitrary_tree(rng, 100))
            x = rng.integers(0, 1 << 20, (8, 4))
        for number, row in enumerate(x):
            conf_min = int(rng.integers(0, 101))
            if number % 3 == 0:  # the edge: confidence exactly CONF_MIN (low_conf is confidence < CONF_MIN)
                conf_min = int(predict(pair, row, 0).confidence[0])
            load(dut, pair, conf_min)
            want = predict(pair, row, conf_min)
            dut.features.value = pack(list(row), 20)
            dut.start.value = 1
            await FallingEdge(dut.clk)
            dut.start.value = 0
            for clock in range(1, latency):
                assert int(dut.valid.value) == 0, f"valid {latency - clock} clocks early"
                assert int(dut.busy.value) == 1, f"busy low {clock} clocks after start"
                await FallingEdge(dut.clk)
            assert int(dut.valid.value) == 1, f"no valid {latency} clocks after start"
            got = (int(dut.label.value), int(dut.confidence.value), int(dut.low_conf.value))
            expected = (int(want.label[0]), int(want.confidence[0]), int(want.low_conf[0]))
            assert got == expected, f"features {list(row)}, CONF_MIN {conf_min}: RTL {got}, model {expected}"
            await FallingEdge(dut.clk)
            assert int(dut.valid.value) == 0, "valid is a one-clock pulse"


# Icarus runs the parallel tree in make test and the walk in make test-all (tb/tree_walk runs the walk on both).
@pytest.mark.parametrize(("tree", "sim"), [("PARALLEL", "icarus"), ("PARALLEL", "verilator"), ("WALK", "verilator"),
                                           pytest.param("WALK", "icarus", marks=pytest.mark.slow)],
                         ids=["PARALLEL-icarus", "PARALLEL-verilator", "WALK-verilator", "WALK-icarus"])
def test_predictor(sim: str, tree: str) -> None:
    run("predstereo_predictor", __file__, sim, {"TREE": tree})
