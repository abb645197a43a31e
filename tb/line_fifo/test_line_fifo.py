# SPDX-License-Identifier: Apache-2.0
"""predstereo_line_fifo in both forms at every legal depth, driven by a writer that keeps the
FIFO's contract (push the clock after push_next, never past DEPTH lines counting the one on the
output) at every fill from empty to full, against a sink whose ready runs from always to mostly
stalled, with resets in the middle of the stream.

Every clock is checked: m_valid is high exactly when the form says (REGISTERED: a line is held,
from the clock after its push; BYPASS: also in the clock of a push into an empty buffer), the line
on the output is the oldest not yet taken, and a line offered and not taken stays put.
"""

from __future__ import annotations

from collections import deque

import cocotb
import numpy as np
import pytest
from cocotb.triggers import FallingEdge, Timer
from predstereo.runners.cocotb_runner import SIMULATORS
from predstereo.tb.common import bench_params, start_clock_and_reset
from predstereo.tb.stimulus import bench_rng
from predstereo.tb.support import run

CLOCKS_PER_PHASE = 600
# Chance per clock that the sink is ready, and that the writer pushes when it may.
PHASES = ((1.0, 1.0), (0.5, 0.5), (0.15, 0.9), (0.9, 0.3), (0.0, 1.0), (1.0, 0.1), (0.5, 1.0))


class FifoTB:
    def __init__(self, dut: object) -> None:
        self.dut = dut
        params = bench_params()
        self.width = int(params["WIDTH"])
        self.depth = int(params["DEPTH"])
        self.bypass = params["BUFFER"] == "BYPASS"
        self.rng, seed = bench_rng(17)
        dut._log.info(f"seed {seed}, {params['BUFFER']}, DEPTH {self.depth}, WIDTH {self.width}")
        self.waiting: deque[int] = deque()  # pushed and not taken, oldest first
        self.push_now = False  # the writer's register: push_next of the clock before
        self.taken = 0
        for name in ("push_next", "push", "push_data", "m_ready"):
            getattr(dut, name).value = 0

    def word(self) -> int:
        return int.from_bytes(self.rng.bytes((self.width + 7) // 8), "little") & ((1 << self.width) - 1)

    async def clock(self, ready_chance: float, push_chance: float) -> None:
        """One clock, called just after a falling edge: drive, check, and wait for the next."""
        dut = self.dut
        ready = bool(self.rng.random() < ready_chance)
        pushed = self.word() if self.push_now else None
        dut.push.value = int(self.push_now)
        dut.push_data.value = self.word() if pushed is None else pushed
        dut.m_ready.value = int(ready)
        await Timer(1, "ns")
        valid = bool(int(dut.m_valid.value))
        held = len(self.waiting)
        expect_valid = held > 0 or (self.bypass and pushed is not None)
        assert valid == expect_valid, f"m_valid {valid} with {held} held, push {pushed is not None}"
        handshake = valid and ready
        # The writer's credit: held, pushed now and next, less the line taken now.
        room = held + int(pushed is not None) + 1 - int(handshake) <= self.depth
        push_next = room and bool(self.rng.random() < push_chance)
        dut.push_next.value = int(push_next)
        if pushed is not None:
            self.waiting.append(pushed)
        if valid:
            data = int(dut.m_data.value)
            wrong = data ^ self.waiting[0]
            assert not wrong, f"line {self.taken}: {bin(wrong).count('1')} bits wrong, lowest at bit {(wrong & -wrong).bit_length() - 1}"
        if handshake:
            self.waiting.popleft()
            self.taken += 1
        self.push_now = push_next
        await FallingEdge(dut.clk)

    async def reset(self) -> None:
        dut = self.dut
        dut.rst.value, dut.push.value, dut.push_next.value = 1, int(self.push_now), 0
        await FallingEdge(dut.clk)
        dut.rst.value = 0
        self.waiting.clear()
        self.push_now = False


@cocotb.test()
async def every_fill(dut: object) -> None:
    """Each phase's ready and push rates, a reset between phases (one in the middle of a burst)."""
    tb = FifoTB(dut)
    await start_clock_and_reset(dut)
    fills = np.zeros(tb.depth + 1, dtype=int)
    for ready_chance, push_chance in PHASES:
        for _ in range(CLOCKS_PER_PHASE):
            fills[min(len(tb.waiting), tb.depth)] += 1
            await tb.clock(ready_chance, push_chance)
        await tb.reset()
        assert not int(dut.m_valid.value), "m_valid survived the reset"
    assert all(fills), f"fills reached: {fills.tolist()} (each from 0 to DEPTH must occur)"
    # Drain: the writer stops, the sink takes everything.
    for _ in range(tb.depth + 3):
        await tb.clock(1.0, 0.0)
    assert not tb.waiting and not int(dut.m_valid.value), "lines left after the drain"
    dut._log.info(f"{tb.taken} lines taken; clocks at each fill: {fills.tolist()}")


# The reader's own shapes (1,025-bit lines, 17 side bits, 8 copies) and a narrow one with an odd slice split.
FORMS = [("REGISTERED", 2), ("REGISTERED", 3), ("REGISTERED", 4), ("BYPASS", 1), ("BYPASS", 2)]
RUNS = [pytest.param(buffer, depth, width, sim, id=f"{buffer}-{depth}-{width}-{sim}",
                     marks=[pytest.mark.slow] if sim == "icarus" and width != 1025 else [])
        for sim in SIMULATORS for buffer, depth in FORMS for width in (1025, 12)]


@pytest.mark.parametrize(("buffer", "depth", "width", "sim"), RUNS)
def test_line_fifo(buffer: str, depth: int, width: int, sim: str) -> None:
    side, copies = (17, 8) if width == 1025 else (3, 3)
    run("predstereo_line_fifo", __file__, sim,
        {"BUFFER": buffer, "DEPTH": depth, "WIDTH": width, "SIDE_WIDTH": side, "COPIES": copies})
