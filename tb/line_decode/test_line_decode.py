# SPDX-License-Identifier: Apache-2.0
"""predstereo_line_decode: every pair of status bytes' counts and EOF bits, with and without tlast,
one status a clock, each checked the clock after; every copy of each slot mask from the count that
reached next_count a clock before its status (row i + 1 is driven beside row i's status, so a mask
a clock early or late shows)."""

from __future__ import annotations

import cocotb
import numpy as np
import pytest
from cocotb.triggers import FallingEdge
from predstereo.constants import BEAT_BYTES, LINE_BYTES, PIXELS_PER_LINE, STATUS_BYTE
from predstereo.features import line_checks
from predstereo.runners.cocotb_runner import SIMULATORS
from predstereo.stream import Stream
from predstereo.tb.common import start_clock_and_reset
from predstereo.tb.support import run

MASK_COPIES = 3


def mask_of(count: int) -> int:
    """Slots below the count: a line with a bad count carries no pixels, so its mask is free, but
    the RTL's is this one."""
    return (1 << min(count, PIXELS_PER_LINE)) - 1


@cocotb.test(timeout_time=100, timeout_unit="ms")
async def every_status_combination(dut: object) -> None:
    grid = np.array(np.meshgrid(np.arange(32), np.arange(32), [0, 1], [0, 1], [0, 1], [0, 3], indexing="ij"))
    count_l, count_r, eof_l, eof_r, last, reserved = (g.reshape(-1) for g in grid)
    beats = np.zeros((count_l.size, BEAT_BYTES), np.uint8)
    beats[:, STATUS_BYTE] = count_l | (eof_l << 7) | (reserved << 5)
    beats[:, LINE_BYTES + STATUS_BYTE] = count_r | (eof_r << 7)
    stream = Stream(beats, last.astype(bool))
    pixels, proto = line_checks(stream)
    await start_clock_and_reset(dut)
    # The masks' count terms register a clock before the status: row 0's count goes in first.
    dut.next_count_l.value = int(count_l[0])
    dut.next_count_r.value = int(count_r[0])
    await FallingEdge(dut.clk)
    for i in range(len(stream)):
        dut.status_l.value = int(beats[i, STATUS_BYTE])
        dut.status_r.value = int(beats[i, LINE_BYTES + STATUS_BYTE])
        following = (i + 1) % len(stream)
        dut.next_count_l.value = int(count_l[following])
        dut.next_count_r.value = int(count_r[following])
        dut.last.value = int(last[i])
        await FallingEdge(dut.clk)
        assert int(dut.pixel_count.value) == pixels[i], f"status {beats[i, STATUS_BYTE]:#x}/{beats[i, 127]:#x}"
        assert int(dut.proto_error.value) == int(proto[i])
        want_l = sum(mask_of(int(count_l[i])) << (PIXELS_PER_LINE * c) for c in range(MASK_COPIES))
        want_r = sum(mask_of(int(count_r[i])) << (PIXELS_PER_LINE * c) for c in range(MASK_COPIES))
        assert int(dut.slot_valid_l.value) == want_l, f"left masks, row {i}"
        assert int(dut.slot_valid_r.value) == want_r, f"right masks, row {i}"


@pytest.mark.parametrize("sim", SIMULATORS)
def test_line_decode(sim: str) -> None:
    run("predstereo_line_decode", __file__, sim)
