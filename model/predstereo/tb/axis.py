# SPDX-License-Identifier: Apache-2.0
"""An AXI4-Stream source for the pixel port, after cocotbext-axi's AxiStreamSource.

It presents one beat a clock, optionally with idle clocks drawn by a
generator (to test `tvalid` gaps), and records the clock of every handshake
so benches can measure throughput and latency.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator

from cocotb.handle import SimHandleBase
from cocotb.triggers import FallingEdge

from ..stream import Stream
from .common import cycle


def never_idle() -> Iterator[bool]:
    while True:
        yield False


def random_idle(rng: object, probability: float) -> Iterator[bool]:
    """Idle with the given probability each clock; `rng` is a numpy Generator."""
    while True:
        yield bool(rng.random() < probability)  # type: ignore[attr-defined]


class StreamSource:
    def __init__(self, dut: SimHandleBase, prefix: str = "s_axis") -> None:
        self.clk = dut.clk
        self.tdata = getattr(dut, f"{prefix}_tdata")
        self.tvalid = getattr(dut, f"{prefix}_tvalid")
        self.tready = getattr(dut, f"{prefix}_tready")
        self.tlast = getattr(dut, f"{prefix}_tlast")
        self.tvalid.value = 0
        self.tlast.value = 0
        self.tdata.value = 0
        self.handshakes: list[int] = []
        self.stall_cycles = 0

    async def send(
        self,
        stream: Stream,
        idle: Iterator[bool] | None = None,
        on_cycle: Callable[[], None] | None = None,
    ) -> None:
        """Drive every beat of `stream`; returns after the last handshake.

        Must be called just after a falling edge. At each falling edge the
        beat presented since the previous one was taken if `tready` was high
        during that clock; the next beat (or an idle clock) is then driven.
        """
        words = stream.words()
        lasts = [int(v) for v in stream.last]
        idle = idle if idle is not None else never_idle()
        index = 0
        presenting = False
        while index < len(words):
            if next(idle):
                self.tvalid.value = 0
                presenting = False
            else:
                self.tdata.value = words[index]
                self.tlast.value = lasts[index]
                self.tvalid.value = 1
                presenting = True
            ready = bool(self.tready.value)
            await FallingEdge(self.clk)
            if on_cycle is not None:
                on_cycle()
            if presenting and ready:
                self.handshakes.append(cycle())
                index += 1
            elif presenting:
                self.stall_cycles += 1
        self.tvalid.value = 0
        self.tlast.value = 0
