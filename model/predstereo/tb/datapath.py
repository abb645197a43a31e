# SPDX-License-Identifier: Apache-2.0
"""Bench components for `predstereo_datapath`: a feature monitor and a TB that
streams frames, collects results and checks them against the golden model."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

import cocotb
from cocotb.handle import SimHandleBase
from cocotb.triggers import FallingEdge

from ..features import FrameFeatures, stream_features
from ..stream import Stream
from .axis import StreamSource
from .common import cycle, start_clock_and_reset

# SPEC section 6: a result no later than 512 clocks after the last beat; 640 with TEXTURE = 1 (section 8).
LATENCY_LIMIT = 512
TEXTURE_LATENCY_LIMIT = 640


@dataclass(frozen=True)
class Observed:
    cycle: int
    features: FrameFeatures


class FeatureMonitor:
    def __init__(self, dut: SimHandleBase) -> None:
        self.dut = dut
        self.observed: list[Observed] = []

    def sample(self) -> None:
        dut = self.dut
        if int(dut.feat_valid.value):
            self.observed.append(
                Observed(
                    cycle(),
                    FrameFeatures(
                        int(dut.feat_brightness_l.value),
                        int(dut.feat_dark_l.value),
                        int(dut.feat_brightness_r.value),
                        int(dut.feat_dark_r.value),
                        int(dut.feat_pixels.value),
                        bool(int(dut.feat_proto_error.value)),
                        bool(int(dut.feat_overflow.value)),
                        int(dut.feat_texture_l.value),
                        int(dut.feat_texture_r.value),
                    ),
                )
            )

    async def run(self) -> None:
        while True:
            await FallingEdge(self.dut.clk)
            self.sample()


class DatapathTB:
    """Clock, reset, a stream source and a monitor around the datapath."""

    def __init__(self, dut: SimHandleBase, pixel_count_width: int = 24, texture: bool = False) -> None:
        self.dut = dut
        self.texture = texture
        self.latency_limit = TEXTURE_LATENCY_LIMIT if texture else LATENCY_LIMIT
        self.source = StreamSource(dut)
        self.monitor = FeatureMonitor(dut)
        self.pixel_count_width = pixel_count_width
        self.expected: list[FrameFeatures] = []
        self.last_beat_cycles: list[int] = []

    async def start(self) -> None:
        await start_clock_and_reset(self.dut)
        cocotb.start_soon(self.monitor.run())

    async def send(self, stream: Stream, idle: Iterator[bool] | None = None) -> None:
        first = len(self.source.handshakes)
        await self.source.send(stream, idle)
        taken = self.source.handshakes[first:]
        self.last_beat_cycles += [c for c, last in zip(taken, stream.last, strict=True) if last]
        self.expected += stream_features(stream, self.pixel_count_width)

    async def drain(self, limit: int = 2 * TEXTURE_LATENCY_LIMIT) -> None:
        """Wait until every expected result is out, or `limit` clocks pass."""
        for _ in range(limit):
            if len(self.monitor.observed) >= len(self.expected):
                break
            await FallingEdge(self.dut.clk)
        # A few more clocks, so that a spurious extra result would be seen.
        for _ in range(8):
            await FallingEdge(self.dut.clk)

    def latencies(self) -> list[int]:
        return [o.cycle - c for o, c in zip(self.monitor.observed, self.last_beat_cycles, strict=False)]

    def check(self) -> None:
        """Every frame in gives exactly one result out, bit-exact, within the latency limit."""
        got = [o.features for o in self.monitor.observed]
        assert len(got) == len(self.expected), f"{len(self.expected)} frames in, {len(got)} results out"
        for index, (rtl, model) in enumerate(zip(got, self.expected, strict=True)):
            assert rtl == model, f"frame {index}: RTL {rtl} != model {model}"
            # A TEXTURE = 0 build reports T as 0; a TEXTURE = 1 build as the model computes it.
            want = model.texture() if self.texture else (0, 0)
            assert rtl.texture() == want, f"frame {index}: RTL T {rtl.texture()} != {want}"
        worst = max(self.latencies(), default=0)
        assert worst <= self.latency_limit, f"latency {worst} clocks exceeds {self.latency_limit}"
