# SPDX-License-Identifier: Apache-2.0
"""predstereo_squarer, every mode, against the product-table model and a**2: every 3rd input
and 0xFFFF on Verilator, every 7th on Icarus (slower per clock), all 65536 with -m slow. Both
strides are coprime with 256, so every value of each byte is met; the proofs of formal/squarer.sby
cover every input in every mode (MUL in make test, SERIAL and LUT in make formal)."""

from __future__ import annotations

from collections import deque

import cocotb
import numpy as np
import pytest
from cocotb.triggers import FallingEdge
from predstereo.runners.cocotb_runner import SIMULATORS
from predstereo.squarer import lut_square
from predstereo.tb.common import bench_params, cycle, start_clock_and_reset
from predstereo.tb.support import run, with_product_table

LATENCY = 19
SPACING = LATENCY + 1  # a new start must wait for the last square


@cocotb.test(timeout_time=100, timeout_unit="sec")
async def every_input(dut: object) -> None:
    assert np.array_equal(lut_square(np.arange(1 << 16)), np.arange(1 << 16, dtype=np.int64) ** 2), \
        "the three-lookup model itself is wrong"
    # A stride coprime with 256 still meets every value of each byte; the top input is added.
    operands = np.union1d(np.arange(0, 1 << 16, bench_params()["STRIDE"]), [0xFFFF])
    expected = lut_square(operands)
    dut.start.value = 0
    dut.operand.value = 0
    await start_clock_and_reset(dut)
    pending: deque[tuple[int, int]] = deque()
    checked = 0
    next_operand = 0
    while checked < operands.size:
        if next_operand < operands.size and cycle() % SPACING == 0:
            dut.start.value = 1
            dut.operand.value = int(operands[next_operand])
            # The operand is taken at the next rising edge; the square follows LATENCY edges later.
            pending.append((next_operand, cycle() + 1 + LATENCY))
            next_operand += 1
        else:
            dut.start.value = 0
        await FallingEdge(dut.clk)
        if int(dut.done.value):
            operand, due = pending.popleft()
            assert cycle() == due, f"{operand}: done at clock {cycle()}, expected {due}"
            got = int(dut.square.value)
            assert got == int(expected[operand]), f"{int(operands[operand])}^2: {got} != {int(expected[operand])}"
            checked += 1
    assert not pending


@pytest.mark.parametrize("sim", SIMULATORS)
@pytest.mark.parametrize("mode", ["LUT", "MUL", "SERIAL"])
def test_squarer(sim: str, mode: str) -> None:
    stride = 3 if sim == "verilator" else 7
    run("predstereo_squarer", __file__, sim, with_product_table({"SQUARER": mode, "STRIDE": stride}, mode))


@pytest.mark.slow
@pytest.mark.parametrize("mode", ["LUT", "MUL", "SERIAL"])
def test_squarer_every_input(mode: str) -> None:
    run("predstereo_squarer", __file__, "verilator", with_product_table({"SQUARER": mode, "STRIDE": 1}, mode))
