# SPDX-License-Identifier: Apache-2.0
"""predstereo_divider (two lanes) on random and edge operands against Python's integer division."""

from __future__ import annotations

import cocotb
import numpy as np
import pytest
from predstereo.runners.cocotb_runner import SIMULATORS
from predstereo.tb.common import bench_params, clock_checking_done, cycle, start_clock_and_reset
from predstereo.tb.stimulus import bench_rng
from predstereo.tb.support import run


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
    # The operands count in the start clock only (they read 0 otherwise).
    # Divisions alternate between the two lanes. A lane's division takes
    # 2 quotient_width clocks (a trial and a commit clock per step) and may
    # be followed on that lane in its last commit: starts quotient_width
    # apart do exactly that; the finaliser's quotient_width + 1 and a wider
    # gap leave a lane idle for one clock or more.
    quotients: dict[int, int] = {}
    idle = {"start": 0, "dividend": 0, "divisor": 0}

    async def clock_until(when: int) -> None:
        await clock_checking_done(dut, when, quotients, "quotient", idle)

    pairs = operand_pairs(rng, divisor_width, quotient_width)
    started = cycle()
    for index, (dividend, divisor) in enumerate(pairs):
        quotients[started + 2 * quotient_width + 1] = dividend // divisor
        dut.dividend.value, dut.divisor.value = dividend, divisor
        dut.start.value = 1 << (index % 2)
        started += quotient_width + (0, 1, 3)[(index // 2) % 3]
        await clock_until(started)
    await clock_until(started + 2 * quotient_width + 4)
    assert max(quotients) < cycle(), "the last division was not checked"


@pytest.mark.parametrize("sim", SIMULATORS)
@pytest.mark.parametrize("divisor_width,quotient_width", [(24, 20), (10, 20), (8, 4)])
def test_divider(sim: str, divisor_width: int, quotient_width: int) -> None:
    run("predstereo_divider", __file__, sim, {"DIVISOR_WIDTH": divisor_width, "QUOTIENT_WIDTH": quotient_width})
