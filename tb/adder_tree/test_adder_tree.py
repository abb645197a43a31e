# SPDX-License-Identifier: Apache-2.0
"""predstereo_adder_tree (byte trees and the popcount tree) against Python sums."""

from __future__ import annotations

import cocotb
import numpy as np
import pytest
from cocotb.triggers import FallingEdge, Timer
from predstereo.runners.cocotb_runner import SIMULATORS
from predstereo.tb.common import bench_params, pack, start_clock_and_reset
from predstereo.tb.stimulus import bench_rng
from predstereo.tb.support import run


def tree_vectors(rng: np.random.Generator, n: int, width: int) -> list[np.ndarray]:
    top = (1 << width) - 1
    extremes = [np.zeros(n, np.int64), np.full(n, top, np.int64)]
    extremes += [np.eye(n, dtype=np.int64)[i] * top for i in range(n)]
    extremes += [np.where(np.arange(n) % 2 == parity, top, 0) for parity in (0, 1)]
    return extremes + [rng.integers(0, top + 1, n) for _ in range(300)]


@cocotb.test(timeout_time=50, timeout_unit="ms")
async def sums_match(dut: object) -> None:
    p = bench_params()
    n, width, mask = p["N_INPUTS"], p["IN_WIDTH"], p["PIPE_MASK"]
    latency = bin(mask & ((1 << (max(n - 1, 0).bit_length() + 1)) - 1)).count("1")
    rng, _ = bench_rng(21)
    vectors = tree_vectors(rng, n, width)
    await start_clock_and_reset(dut)
    for i in range(len(vectors) + latency):
        if i < len(vectors):
            dut.operands.value = pack(vectors[i], width)
        await Timer(1, "ns")
        if i >= latency:
            expected = int(vectors[i - latency].sum())
            assert int(dut.sum.value) == expected, f"vector {i - latency}: {int(dut.sum.value)} != {expected}"
        await FallingEdge(dut.clk)


CONFIGS = [
    (21, 8, 0x00),   # the channel tree, combinational
    (21, 8, 0x20),   # the channel tree as the datapath uses it
    (21, 8, 0x3F),   # every level registered
    (21, 1, 0x24),   # the dark popcount tree
    (5, 3, 0x03),
    (2, 4, 0x01),
    (1, 8, 0x00),
]


@pytest.mark.parametrize("sim", SIMULATORS)
@pytest.mark.parametrize("n_inputs,in_width,pipe_mask", CONFIGS)
def test_adder_tree(sim: str, n_inputs: int, in_width: int, pipe_mask: int) -> None:
    run("predstereo_adder_tree", __file__, sim, {"N_INPUTS": n_inputs, "IN_WIDTH": in_width, "PIPE_MASK": pipe_mask})
