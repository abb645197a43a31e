# SPDX-License-Identifier: Apache-2.0
"""predstereo_weight, the bit-serial weighting, against the golden model's brightness and plain
integer sums. The finaliser only reads `scaled` after a blue square (red, green, blue in turn);
this bench also takes the channels in any order and reads every partial sum, so the high half's
registered carry is checked where a square with weight bit 7 set (green) is the last one added."""

from __future__ import annotations

import cocotb
import numpy as np
import pytest
from predstereo.constants import BRIGHTNESS_SHIFT, WEIGHT_B, WEIGHT_G, WEIGHT_R
from predstereo.features import brightness_from_means
from predstereo.runners.cocotb_runner import SIMULATORS
from predstereo.tb.common import clock_checking_done, cycle, start_clock_and_reset
from predstereo.tb.stimulus import bench_rng
from predstereo.tb.support import run

WEIGHTS = (WEIGHT_R, WEIGHT_G, WEIGHT_B, 0)  # by channel; channel 3 adds nothing
DONE_DELAY = 10  # load in clock t, `done` and the sum in clock t + 10
MIN_GAP = DONE_DELAY  # a restart must not clear a sum before its done is read
TOP_MEAN = (1 << 16) - 1  # means are below 2^16 (S <= 255 N, 8 fraction bits)


def groups(rng: np.random.Generator) -> list[list[tuple[int, int]]]:
    """Sums of (channel, mean) squares, each channel at most once so the sum stays below 2^40."""
    out: list[list[tuple[int, int]]] = [
        [(0, TOP_MEAN), (1, TOP_MEAN), (2, TOP_MEAN)],  # white: the full scale
        [(0, 0), (1, 0), (2, 0)],
        [(2, TOP_MEAN), (0, TOP_MEAN), (1, TOP_MEAN)],  # green last: its bit 7 is the last add
        [(1, TOP_MEAN)], [(1, 1)], [(3, TOP_MEAN)],
    ]
    for _ in range(60):  # the finaliser's order, random means
        out.append([(c, int(rng.integers(0, TOP_MEAN + 1))) for c in range(3)])
    for _ in range(60):  # any order and any subset, random means
        channels = rng.permutation(4)[: int(rng.integers(1, 4))]
        out.append([(int(c), int(rng.integers(0, TOP_MEAN + 1))) for c in channels])
    return out


@cocotb.test(timeout_time=100, timeout_unit="ms")
async def sums_match(dut: object) -> None:
    rng, _ = bench_rng(53)
    dut.load.value = 0
    dut.restart.value = 0
    dut.channel.value = 0
    dut.square.value = 0
    await start_clock_and_reset(dut)
    expected: dict[int, int] = {}  # done clock -> scaled
    golden_checked = 0
    idle = {"load": 0, "restart": 0, "square": 0}

    async def clock_until(when: int) -> None:
        await clock_checking_done(dut, when, expected, "scaled", idle)

    when = cycle()
    for group in groups(rng):
        total = 0
        for index, (channel, mean) in enumerate(group):
            total += WEIGHTS[channel] * mean * mean
            expected[when + DONE_DELAY] = total >> BRIGHTNESS_SHIFT
            dut.load.value, dut.restart.value = 1, int(index == 0)
            dut.channel.value, dut.square.value = channel, mean * mean
            when += MIN_GAP + int(rng.integers(0, 12))
            await clock_until(when)
        if [c for c, _ in group] == [0, 1, 2]:
            # The plain sum agrees with the golden model's brightness formula.
            means = np.array([[m for _, m in group]], np.int64)
            assert int(brightness_from_means(means)[0]) == total >> BRIGHTNESS_SHIFT
            golden_checked += 1
    await clock_until(when + DONE_DELAY + 2)
    assert max(expected) < cycle(), "the last sum was not checked"
    assert golden_checked >= 60


@pytest.mark.parametrize("sim", SIMULATORS)
def test_weight(sim: str) -> None:
    run("predstereo_weight", __file__, sim)
