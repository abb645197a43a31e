# SPDX-License-Identifier: Apache-2.0
"""A cocotb model of the ISP's dual-ported line SRAM of SPEC section 7, and frames laid out in it.

Each port answers a read READ_LATENCY clocks after its enable and cannot be
stalled. In every clock no read is due, the port drives fresh random bits, so
a reader that samples rdata at the wrong clock, or relies on the SRAM holding
its output, reads garbage and fails its checks. Addresses wrap modulo
2^ADDR_WIDTH; a line never written reads as random bits too.

The model drives rdata at the falling edge, half a clock after the rising
edge that a real SRAM would drive it at: the reader samples it at the next
rising edge either way. It reads the enables at the falling edge, which is
safe where they depend only on registers (the reader's do, as long as the
sink's tready is a register's); a bench whose tready comes from the Python
side calls `step` itself after driving it.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field

import numpy as np
from cocotb.handle import SimHandleBase
from cocotb.triggers import FallingEdge

from ..stream import LINE_BYTES, Stream
from .common import cycle

PORTS = ("l", "r")
LINE_BITS = 8 * LINE_BYTES


@dataclass(frozen=True)
class Read:
    cycle: int
    port: str
    address: int


@dataclass
class SramModel:
    dut: SimHandleBase
    latency: int
    addr_width: int
    rng: np.random.Generator = field(default_factory=np.random.default_rng)
    prefix: str = "sram"
    lines: dict[int, int] = field(default_factory=dict)
    reads: list[Read] = field(default_factory=list)

    def __post_init__(self) -> None:
        if self.latency not in (1, 2):
            raise ValueError(f"READ_LATENCY must be 1 or 2, not {self.latency}")
        self.size = 1 << self.addr_width
        self.due: dict[str, deque[int | None]] = {p: deque([None] * self.latency) for p in PORTS}
        for port in PORTS:
            self.signal(port, "rdata").value = self.garbage()

    def signal(self, port: str, name: str) -> SimHandleBase:
        return getattr(self.dut, f"{self.prefix}_{port}_{name}")

    def garbage(self) -> int:
        return int.from_bytes(self.rng.bytes(LINE_BYTES), "little")

    def write_line(self, address: int, word: int) -> None:
        self.lines[address % self.size] = word

    def write_frame(self, stream: Stream, left_base: int, right_base: int) -> None:
        """Line k of the frame's left image at left_base + k, of its right image at right_base + k."""
        mask = (1 << LINE_BITS) - 1
        for k, word in enumerate(stream.words()):
            self.write_line(left_base + k, word & mask)
            self.write_line(right_base + k, word >> LINE_BITS)

    def read(self, address: int) -> int:
        address %= self.size
        return self.lines[address] if address in self.lines else self.garbage()

    def step(self) -> None:
        """One clock, called at its falling edge: drive the reads due now, take this clock's enables."""
        for port in PORTS:
            due = self.due[port].popleft()
            self.signal(port, "rdata").value = self.garbage() if due is None else self.read(due)
            if int(self.signal(port, "en").value):
                address = int(self.signal(port, "addr").value)
                self.reads.append(Read(cycle(), port, address))
                self.due[port].append(address)
            else:
                self.due[port].append(None)

    async def run(self) -> None:
        """Every clock at its falling edge (for enables that depend on registers only)."""
        while True:
            await FallingEdge(self.dut.clk)
            self.step()


def frame_lines(length: int, base: int, size: int) -> list[int]:
    """The addresses of a frame's lines, wrapping at the end of the SRAM."""
    return [(base + k) % size for k in range(length)]
