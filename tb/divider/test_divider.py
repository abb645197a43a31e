"""predstereo_divider on random and edge operands against Python's integer division."""

from __future__ import annotations

import cocotb
import numpy as np
import pytest
from cocotb.triggers import FallingEdge
from predstereo.sim.bench import bench_params, cycle, start_clock_and_reset
from predstereo.sim.runner import SIMULATORS
from predstereo.sim.stimulus import bench_rng
from tb_support import run


def operand_pairs(rng: np.random.Generator, divisor_width: int, quotient_width: int) -> list[tuple[int, int]]:
    """Pairs meeting the divider's precondition: dividend < divisor * 2^quotient_width."""
    top_divisor = (1 << divisor_width) - 1
    pairs = []
    for divisor in [1, 2, 3, 21, top_divisor, top_divisor - 1, 1 << (divisor_width - 1)]:
        limit = divisor << quotient_width
        for dividend in [0, 1, divisor - 1, divisor, limit - 1, limit // 2, 255 * divisor << 8]:
            if 0 <= dividend < limit:
                pairs.append((dividend, divisor))
    # The feature divisions themselves: S*256/N with S <= 255 N and D*2^19/N with D <= N.
    for _ in range(150):
        n = int(rng.integers(1, top_divisor + 1))
        pairs.append((int(rng.integers(0, 255 * n + 1)) << 8, n))
        pairs.append((int(rng.integers(0, n + 1)) << 19, n))
    for _ in range(150):
        divisor = int(rng.integers(1, top_divisor + 1))
        pairs.append((int(rng.integers(0, divisor << quotient_width)), divisor))
    return [(a, b) for a, b in pairs if a < b << quotient_width]


@cocotb.test(timeout_time=100, timeout_unit="ms")
async def quotients_match(dut: object) -> None:
    p = bench_params()
    divisor_width, quotient_width = p["DIVISOR_WIDTH"], p["QUOTIENT_WIDTH"]
    rng, _ = bench_rng(41)
    dut.start.value = 0
    await start_clock_and_reset(dut)
    pairs = operand_pairs(rng, divisor_width, quotient_width)
    # Operands hold from the clock before `start` through the start clock.
    # Every other division starts in the clock its predecessor is done, as
    # the finaliser starts them, with its operands set in the clock before.
    dut.dividend.value, dut.divisor.value = pairs[0]
    await FallingEdge(dut.clk)
    for index, (dividend, divisor) in enumerate(pairs):
        dut.start.value = 1
        started = cycle() + 1
        await FallingEdge(dut.clk)
        dut.start.value = 0
        dut.dividend.value = 0  # the divider must have sampled its operands
        dut.divisor.value = 0
        back_to_back = index % 2 == 0 and index + 1 < len(pairs)
        while cycle() < started + quotient_width - 1:
            assert not int(dut.done.value), f"done after {cycle() - started} clocks"
            await FallingEdge(dut.clk)
        if index + 1 < len(pairs):
            dut.dividend.value, dut.divisor.value = pairs[index + 1]
        await FallingEdge(dut.clk)
        assert int(dut.done.value), f"no done after {quotient_width} clocks"
        got = int(dut.quotient.value)
        assert got == dividend // divisor, f"{dividend} / {divisor}: {got} != {dividend // divisor}"
        if not back_to_back:
            await FallingEdge(dut.clk)
            assert not int(dut.done.value), "done lasts one clock"


@pytest.mark.parametrize("sim", SIMULATORS)
@pytest.mark.parametrize("divisor_width,quotient_width", [(24, 20), (10, 20), (8, 4)])
def test_divider(sim: str, divisor_width: int, quotient_width: int) -> None:
    run("predstereo_divider", __file__, sim, {"DIVISOR_WIDTH": divisor_width, "QUOTIENT_WIDTH": quotient_width})
