# SPDX-License-Identifier: Apache-2.0
"""predstereo_sram_reader against a dual-port SRAM model (predstereo.tb.sram) of both read
latencies: every frame length from 0 to 300 lines, bases anywhere (a third of the frames
cross the address wrap), sink back-pressure from none to heavy, extra starts while busy
(including in the clock of the last beat), frames back to back, and a reset mid-frame.

Each frame's lines are written into the SRAM just before it starts, with random contents.
Every beat is checked against the SRAM, in order, none missing or doubled; every address of
the frame is read exactly once per port and no other; a beat held under back-pressure stays
put; `busy`, `start_ignored` and the clock counts follow SPEC section 7.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field

import cocotb
import numpy as np
import pytest
from cocotb.triggers import FallingEdge, Timer
from predstereo.builds import reader_first_beat
from predstereo.runners.cocotb_runner import SIMULATORS
from predstereo.tb.common import bench_params, cycle, start_clock_and_reset
from predstereo.tb.sram import LINE_BITS, SramModel, frame_lines
from predstereo.tb.stimulus import bench_rng
from predstereo.tb.support import run

MAX_LINES = 300
# Simulated time per test: about 10x what each needs, so a reader that never finishes fails, not hangs.
TIMEOUT_MS = 3
SWEEP_TIMEOUT_MS = 15


def ready_pattern(rng: np.random.Generator, name: str) -> Iterator[bool]:
    """The sink's tready, clock by clock."""
    if name == "always":
        while True:
            yield True
    if name == "one in four":
        while True:
            yield from (True, False, False, False)
    if name == "bursts":
        while True:
            yield from [True] * int(rng.integers(1, 9))
            yield from [False] * int(rng.integers(1, 9))
    probability = {"random half": 0.5, "mostly stalled": 0.15, "mostly ready": 0.9}[name]
    while True:
        yield bool(rng.random() < probability)


PATTERNS = ("always", "random half", "mostly stalled", "mostly ready", "bursts", "one in four")
# Past 64 lines, the patterns that stall less, to keep the sweep's clock count down.
LONG_PATTERNS = ("always", "mostly ready", "random half", "bursts")
SHORT_LINES = 64


@dataclass
class Frame:
    lines: int
    left_base: int
    right_base: int
    pattern: str
    extra_starts: float = 0.0     # chance per clock of a start while the frame runs
    start_on_last: bool = False   # a start in the clock of the last beat's handshake
    expected: list[int] = field(default_factory=list)


@dataclass
class Outcome:
    start: int
    beats: list[tuple[int, int, bool]] = field(default_factory=list)  # (clock, tdata, tlast)
    ignored_driven: int = 0
    ignored_seen: int = 0


class ReaderTB:
    def __init__(self, dut: object) -> None:
        self.dut = dut
        params = bench_params()
        self.latency = int(params["READ_LATENCY"])
        self.issue_ahead = int(params["ISSUE_AHEAD"])
        self.addr_width = int(params["ADDR_WIDTH"])
        self.size = 1 << self.addr_width
        self.rng, seed = bench_rng(91)
        dut._log.info(f"seed {seed}, READ_LATENCY {self.latency}, ADDR_WIDTH {self.addr_width}")
        self.sram = SramModel(dut, self.latency, self.addr_width, self.rng)
        for name in ("start", "left_base", "right_base", "lines", "m_axis_tready"):
            getattr(dut, name).value = 0

    def random_base(self, lines: int, wrap: bool) -> int:
        if wrap and lines > 1:
            return self.size - int(self.rng.integers(1, min(lines, self.size)))
        return int(self.rng.integers(0, self.size))

    def random_frame(self, lines: int, pattern: str, extra_starts: float = 0.0, start_on_last: bool = False) -> Frame:
        wrap = self.rng.random() < 1 / 3
        return Frame(lines, self.random_base(lines, wrap), self.random_base(lines, wrap), pattern, extra_starts, start_on_last)

    def load(self, frame: Frame) -> None:
        """Random lines at the frame's addresses; the beats it must give, left line low."""
        for base in (frame.left_base, frame.right_base):
            for address in frame_lines(frame.lines, base, self.size):
                self.sram.write_line(address, int.from_bytes(self.rng.bytes(LINE_BITS // 8), "little"))
        left = frame_lines(frame.lines, frame.left_base, self.size)
        right = frame_lines(frame.lines, frame.right_base, self.size)
        frame.expected = [self.sram.read(r) << LINE_BITS | self.sram.read(lf) for lf, r in zip(left, right, strict=True)]

    async def read_frame(self, frame: Frame) -> Outcome:
        """Start the frame in this clock (call just after a falling edge) and run until it is done."""
        dut = self.dut
        self.load(frame)
        ready = ready_pattern(self.rng, frame.pattern)
        reads_before = len(self.sram.reads)
        dut.left_base.value, dut.right_base.value, dut.lines.value = frame.left_base, frame.right_base, frame.lines
        outcome = Outcome(start=cycle())
        held: tuple[int, bool] | None = None  # a beat offered and not taken in the clock before
        first = True
        idle_after = 0
        # The most clocks a frame may take: the slowest pattern is ready one clock in about seven.
        limit = 10 * frame.lines + 50
        while True:
            assert cycle() - outcome.start < limit, f"the frame of {frame.lines} lines took over {limit} clocks"
            dut.start.value = int(first)
            dut.m_axis_tready.value = tready = next(ready)
            await Timer(1, "ns")
            self.sram.step()
            busy = bool(int(dut.busy.value))
            tvalid, tlast = bool(int(dut.m_axis_tvalid.value)), bool(int(dut.m_axis_tlast.value))
            if not first and busy:
                last_handshake = tvalid and tready and tlast
                if (frame.start_on_last and last_handshake) or self.rng.random() < frame.extra_starts:
                    # a start with another frame's settings, which must change nothing
                    dut.start.value = 1
                    dut.left_base.value, dut.lines.value = int(self.rng.integers(0, self.size)), int(self.rng.integers(1, 9))
                    outcome.ignored_driven += 1
            await Timer(1, "ns")
            outcome.ignored_seen += int(dut.start_ignored.value)
            if first:
                assert not int(dut.start_ignored.value), "a start while idle was reported as ignored"
            if tvalid:
                beat = (int(dut.m_axis_tdata.value), tlast)
                if held is not None:
                    assert beat == held, f"clock {cycle()}: the beat changed while the sink held it"
                if tready:
                    outcome.beats.append((cycle(), *beat))
                held = None if tready else beat
            else:
                assert held is None, f"clock {cycle()}: tvalid fell before the sink took the beat"
            first = False
            await FallingEdge(dut.clk)
            if not int(dut.busy.value):
                idle_after += 1
                # past the last beat, a few more clocks in which nothing may happen
                if idle_after > self.latency + 2:
                    break
        dut.start.value = 0
        self.check(frame, outcome, reads_before)
        return outcome

    def check(self, frame: Frame, outcome: Outcome, reads_before: int) -> None:
        tag = f"frame of {frame.lines} lines at {frame.left_base:#x}/{frame.right_base:#x}, tready {frame.pattern}"
        got = [data for _, data, _ in outcome.beats]
        assert len(got) == frame.lines, f"{tag}: {len(got)} beats"
        wrong = [k for k, (g, e) in enumerate(zip(got, frame.expected, strict=True)) if g != e]
        assert not wrong, f"{tag}: beats {wrong[:5]} differ from the SRAM"
        lasts = [k for k, (_, _, last) in enumerate(outcome.beats) if last]
        assert lasts == ([frame.lines - 1] if frame.lines else []), f"{tag}: tlast on beats {lasts}"
        reads = self.sram.reads[reads_before:]
        for port, base in (("l", frame.left_base), ("r", frame.right_base)):
            addresses = [r.address for r in reads if r.port == port]
            assert addresses == frame_lines(frame.lines, base, self.size), f"{tag}: port {port} read {addresses[:8]}..."
        assert outcome.ignored_seen == outcome.ignored_driven, \
            f"{tag}: {outcome.ignored_seen} starts reported ignored, {outcome.ignored_driven} driven while busy"
        if frame.pattern == "always" and frame.lines:
            clocks = [c for c, _, _ in outcome.beats]
            first_beat = clocks[0] - outcome.start
            assert first_beat == reader_first_beat(self.latency, self.issue_ahead), f"{tag}: first beat {first_beat} clocks after start"
            assert clocks == list(range(clocks[0], clocks[0] + frame.lines)), f"{tag}: a clock without a beat at full speed"


async def start(dut: object) -> ReaderTB:
    tb = ReaderTB(dut)
    await start_clock_and_reset(dut)
    return tb


@cocotb.test(timeout_time=SWEEP_TIMEOUT_MS, timeout_unit="ms")
async def every_length(dut: object) -> None:
    """Every length from 0 to MAX_LINES (past SHORT_LINES, every STRIDE-th), each with a
    back-pressure pattern and bases of its own."""
    tb = await start(dut)
    stride = int(bench_params().get("STRIDE", 1))
    for lines in [*range(SHORT_LINES + 1), *range(SHORT_LINES + 1, MAX_LINES + 1, stride)]:
        patterns = PATTERNS if lines <= SHORT_LINES else LONG_PATTERNS
        frame = tb.random_frame(lines, patterns[lines % len(patterns)])
        outcome = await tb.read_frame(frame)
        if lines == 0:
            assert not outcome.beats


@cocotb.test(timeout_time=TIMEOUT_MS, timeout_unit="ms")
async def starts_while_busy(dut: object) -> None:
    """Extra starts at random clocks while a frame runs, and one in the clock of its last beat:
    each is reported on start_ignored and changes nothing; the frame after is read in full."""
    tb = await start(dut)
    driven = []
    for index in range(24):
        lines = int(tb.rng.integers(1, 80))
        frame = tb.random_frame(lines, PATTERNS[index % len(PATTERNS)], extra_starts=0.2, start_on_last=index % 2 == 0)
        driven.append((await tb.read_frame(frame)).ignored_driven)
    # What the stimulus did (read_frame checks each start was reported): every frame with a start in
    # its last beat's clock had one, and the random ones came on top.
    assert all(d > 0 for d in driven[::2]) and sum(driven) > len(driven), f"starts driven while busy: {driven}"


@cocotb.test(timeout_time=TIMEOUT_MS, timeout_unit="ms")
async def back_to_back(dut: object) -> None:
    """With the sink always ready and each start in the first clock busy is low, frames follow
    one another a clock more apart (last beat to next first beat) than a start takes to its first
    beat, one beat a clock inside each."""
    tb = await start(dut)
    dut = tb.dut
    previous_last = None
    for lines in (1, 2, 3, 7, 21, 64, 5):
        frame = tb.random_frame(lines, "always")
        # read_frame waits READ_LATENCY + 3 idle clocks after each frame: start instead as soon as busy falls
        tb.load(frame)
        dut.left_base.value, dut.right_base.value, dut.lines.value = frame.left_base, frame.right_base, lines
        dut.m_axis_tready.value = 1
        while int(dut.busy.value):
            await step_clock(tb, None)
        start_clock = cycle()
        beats = await step_clock(tb, start_clock)
        while int(dut.busy.value):
            beats += await step_clock(tb, None)
        clocks = [c for c, _ in beats]
        assert [d for _, d in beats] == frame.expected, f"{lines} lines: beats differ from the SRAM"
        first_beat = start_clock + reader_first_beat(tb.latency, tb.issue_ahead)
        assert clocks == list(range(first_beat, first_beat + lines))
        if previous_last is not None:
            gap = clocks[0] - previous_last
            assert gap == reader_first_beat(tb.latency, tb.issue_ahead) + 1, f"gap {gap} clocks between frames"
        previous_last = clocks[-1]


async def step_clock(tb: ReaderTB, start_clock: int | None) -> list[tuple[int, int]]:
    """One clock with tready high (and start when start_clock is given); the beat taken, if any."""
    dut = tb.dut
    dut.start.value = int(start_clock is not None)
    await Timer(1, "ns")
    tb.sram.step()
    await Timer(1, "ns")
    taken = [(cycle(), int(dut.m_axis_tdata.value))] if int(dut.m_axis_tvalid.value) else []
    await FallingEdge(dut.clk)
    dut.start.value = 0
    return taken


@cocotb.test(timeout_time=TIMEOUT_MS, timeout_unit="ms")
async def reset_mid_frame(dut: object) -> None:
    """rst in the middle of a frame under back-pressure: busy drops, nothing of that frame comes
    out after it, and the next frame is read in full."""
    tb = await start(dut)
    dut = tb.dut
    frame = tb.random_frame(200, "random half")
    tb.load(frame)
    dut.left_base.value, dut.right_base.value, dut.lines.value = frame.left_base, frame.right_base, frame.lines
    dut.start.value = 1
    ready = ready_pattern(tb.rng, "random half")
    for _ in range(60):
        dut.m_axis_tready.value = next(ready)
        await Timer(1, "ns")
        tb.sram.step()
        await FallingEdge(dut.clk)
        dut.start.value = 0
    dut.rst.value = 1
    tb.sram.step()
    await FallingEdge(dut.clk)
    dut.rst.value = 0
    assert not int(dut.busy.value) and not int(dut.m_axis_tvalid.value), "busy or tvalid survived rst"
    for _ in range(5):
        tb.sram.step()
        await FallingEdge(dut.clk)
        assert not int(dut.m_axis_tvalid.value) and not int(dut.sram_l_en.value), "the cut frame went on after rst"
    await tb.read_frame(tb.random_frame(90, "bursts"))


# Every form on Verilator; on Icarus the speed profile's (latency 1, the ring) in make test, the rest in make test-all.
READER_RUNS = [pytest.param(latency, issue_ahead, sim, id=f"{latency}-{issue_ahead}-{sim}",
                            marks=[pytest.mark.slow] if sim == "icarus" and (latency, issue_ahead) != (1, 1) else [])
               for sim in SIMULATORS for issue_ahead in (1, 0) for latency in (1, 2)]


@pytest.mark.parametrize(("latency", "issue_ahead", "sim"), READER_RUNS)
def test_sram_reader(sim: str, latency: int, issue_ahead: int) -> None:
    """Both forms (ISSUE_AHEAD 1: the ring, the speed profile's; 0: the bypass, the area profile's): the same
    beats, a beat every clock at full speed, the first beat top_build.reader_first_beat clocks after the start."""
    # Icarus runs this bench about 3x slower: it sweeps every third length past SHORT_LINES.
    run("predstereo_sram_reader", __file__, sim, {"READ_LATENCY": latency, "ISSUE_AHEAD": issue_ahead, "ADDR_WIDTH": 10,
                                                 "STRIDE": 3 if sim == "icarus" else 1})


def test_sram_reader_wide_addresses() -> None:
    """The default ADDR_WIDTH (20): the counters and the wrap at their full width (the ring form, the default)."""
    run("predstereo_sram_reader", __file__, "verilator", {"READ_LATENCY": 2, "ISSUE_AHEAD": 1, "ADDR_WIDTH": 20})
