# SPDX-License-Identifier: Apache-2.0
"""Frames sent to predstereo_sram_top through its SRAM: the counterpart of StreamSource.

`send` lays a frame's left and right lines into the SRAM model at random
bases (a quarter of the frames cross the address wrap), sets SRAM_LEFT_BASE,
SRAM_RIGHT_BASE and SRAM_LINES over APB, waits for the reader to be idle,
starts it (the `frame_start` pin, or CTRL bit 3), and returns after the
frame's last beat has passed from the reader to predstereo_top. It records
the clock of every beat handed over, so the top's scoreboard and the latency
figures read the same handshakes as with a stream source.
"""

from __future__ import annotations

from collections.abc import Awaitable, Callable, Sequence

import cocotb
import numpy as np
from cocotb.handle import SimHandleBase
from cocotb.triggers import FallingEdge

from .. import regmap
from ..errors import InputError
from ..stream import Stream
from .common import cycle
from .sram import SramModel

# An APB write: (address, data), awaited in order.
Program = Callable[[Sequence[tuple[int, int]]], Awaitable[None]]


class SramFront:
    def __init__(self, dut: SimHandleBase, latency: int, addr_width: int, program: Program,
                 rng: np.random.Generator | None = None) -> None:
        self.dut = dut
        self.rng = rng if rng is not None else np.random.default_rng(0)
        self.sram = SramModel(dut, latency, addr_width, self.rng)
        self.program = program
        self.handshakes: list[int] = []
        self.lasts: list[bool] = []
        self.stall_cycles = 0  # clocks a beat waited with tready low
        self.starts: list[int] = []  # the rising edge at which the reader took each frame's start
        self.ctrl_for_start: int | None = None  # None: start by the pin; else the CTRL word written with bit 3
        dut.frame_start.value = 0
        cocotb.start_soon(self.run())

    async def run(self) -> None:
        """Every clock: the SRAM's reads, and the beat the reader hands over (its tvalid, tready and
        tlast are registers', so they are settled at the falling edge). A handshake is numbered by
        the rising edge that takes the beat, as StreamSource numbers it: the next one, cycle() + 1."""
        dut = self.dut
        while True:
            await FallingEdge(dut.clk)
            self.sram.step()
            if int(dut.beat_tvalid.value):
                if int(dut.beat_tready.value):
                    self.handshakes.append(cycle() + 1)
                    self.lasts.append(bool(int(dut.beat_tlast.value)))
                else:
                    self.stall_cycles += 1

    def bases(self, lines: int) -> tuple[int, int]:
        size = self.sram.size
        if 2 * lines > size:
            raise InputError(f"a frame of {lines:,} lines does not fit twice in an SRAM of {size:,} lines (ADDR_WIDTH)")
        if self.rng.random() < 0.25 and lines > 1:
            left = size - int(self.rng.integers(1, lines))  # the left image crosses the wrap
        else:
            left = int(self.rng.integers(0, size))
        right = (left + lines + int(self.rng.integers(0, size - 2 * lines + 1))) % size
        return left, right

    async def send(self, stream: Stream) -> None:
        """Read one frame through the SRAM; returns after its last beat is handed over. Call just after a falling edge."""
        dut = self.dut
        left, right = self.bases(len(stream))
        self.sram.write_frame(stream, left, right)
        await self.program([(regmap.SRAM_LEFT_BASE, left), (regmap.SRAM_RIGHT_BASE, right), (regmap.SRAM_LINES, len(stream))])
        while int(dut.frame_busy.value):
            await FallingEdge(dut.clk)
        before = len(self.handshakes)
        # The rising edge at which the reader takes the start: the next one for the pin; for CTRL bit 3,
        # the write's access edge (two on) and the registered start's (three on).
        self.starts.append(cycle() + (1 if self.ctrl_for_start is None else 3))
        if self.ctrl_for_start is None:
            dut.frame_start.value = 1
            await FallingEdge(dut.clk)
            dut.frame_start.value = 0
        else:
            await self.program([(regmap.CTRL, self.ctrl_for_start | regmap.CTRL_START)])
        while len(self.handshakes) - before < len(stream):
            await FallingEdge(dut.clk)
        lasts = self.lasts[before:]
        if lasts != [bool(v) for v in stream.last] or not lasts[-1]:
            raise AssertionError(f"the reader handed over tlast on beats {[i for i, v in enumerate(lasts) if v]} "
                                 f"of {len(stream)}, the frame has it on {[i for i, v in enumerate(stream.last) if v]}")
