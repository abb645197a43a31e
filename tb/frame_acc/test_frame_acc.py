# SPDX-License-Identifier: Apache-2.0
"""predstereo_frame_acc (predstereo_frame_count, _sums and _handover), both forms (staged running
totals and clearing accumulators), with the sums 0, 1 or 5 clocks after their line's side band
(SUMS_LATENCY: the count then decides a clock ahead in the staged form): random lines in, each
frame's snapshot out at its handover, against a plain Python sum of the lines the count takes (a
line is taken while N stays within PIXEL_WIDTH bits; the first one past it flags overflow, and so
do the rest).

A model finaliser is busy for a random time after each start. The source keeps the datapath's
rule: after a frame's last line, the next frame's first line waits for the handover (it may
arrive in the handover clock itself).
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import cocotb
import numpy as np
import pytest
from cocotb.triggers import FallingEdge
from predstereo.runners.cocotb_runner import SIMULATORS
from predstereo.tb.common import bench_params, start_clock_and_reset, unpack_totals
from predstereo.tb.stimulus import bench_rng
from predstereo.tb.support import run

CHANNELS = ("l_red", "l_green", "l_blue", "r_red", "r_green", "r_blue")


@dataclass
class Line:
    pixels: int
    sums: list[int]   # CHANNELS order
    dark: tuple[int, int]
    proto: bool


def random_frame(rng: np.random.Generator, lines: int) -> list[Line]:
    out = []
    for _ in range(lines):
        pixels = int(rng.choice([0, 21, int(rng.integers(1, 22))], p=[0.1, 0.5, 0.4]))
        sums = [int(rng.integers(0, 255 * pixels + 1)) for _ in CHANNELS]
        out.append(Line(pixels, sums, (int(rng.integers(0, pixels + 1)), int(rng.integers(0, pixels + 1))), rng.random() < 0.03))
    return out


def expected(frame: list[Line], width: int) -> dict[str, int | bool]:
    limit, raw, n, overflow = (1 << width) - 1, 0, 0, False
    sums, dark = [0] * len(CHANNELS), [0, 0]
    for line in frame:
        raw += line.pixels
        if line.pixels and (overflow or raw > limit):
            overflow = True
            continue
        n += line.pixels
        sums = [s + v for s, v in zip(sums, line.sums, strict=True)]
        dark = [dark[0] + line.dark[0], dark[1] + line.dark[1]]
    return {"pixels": n, **dict(zip(CHANNELS, sums, strict=True)), "l_dark": dark[0], "r_dark": dark[1],
            "proto": any(line.proto for line in frame), "overflow": overflow}


def drive_side(dut: object, line: Line | None, last: bool = False, idle_pixels: int = 0) -> None:
    """The side band: SUMS_LATENCY clocks before the line's sums. Without a line the pixel count is
    `idle_pixels`: the contract leaves it open then, and the datapath holds its last line's."""
    dut.line_valid.value = int(line is not None)
    dut.line_has_pixels.value = int(line is not None and line.pixels > 0)
    dut.line_last.value = int(last)
    dut.line_proto_error.value = int(line is not None and line.proto)
    dut.line_pixels.value = line.pixels if line else idle_pixels


def drive_sums(dut: object, line: Line | None) -> None:
    for name, value in zip(CHANNELS, line.sums if line else [0] * 6, strict=True):
        getattr(dut, f"line_{name}").value = value
    dut.line_l_dark.value = line.dark[0] if line else 0
    dut.line_r_dark.value = line.dark[1] if line else 0


class LaterSums:
    """The lines whose sums are due: each line's sums go in SUMS_LATENCY clocks after its side band."""

    def __init__(self, latency: int) -> None:
        self.latency = latency
        self.clear()

    def clear(self) -> None:
        self.due: deque[Line | None] = deque([None] * self.latency)

    def shift(self, line: Line | None) -> Line | None:
        """Queue this clock's line; return the one whose sums go in now."""
        self.due.append(line)
        return self.due.popleft()


@cocotb.test(timeout_time=200, timeout_unit="ms")
async def frames_match(dut: object) -> None:
    width = int(bench_params().get("PIXEL_WIDTH", 24))
    rng, seed = bench_rng(63)
    dut._log.info("seed %d", seed)
    sums_later = LaterSums(int(bench_params().get("SUMS_LATENCY", 0)))
    dut.finaliser_busy.value = 0
    drive_side(dut, None)
    drive_sums(dut, None)
    await start_clock_and_reset(dut)
    sizes = [1, 1, 2, 3, 60, 1, 120] + [int(rng.integers(1, 90)) for _ in range(30)]
    frames = [random_frame(rng, lines) for lines in sizes]
    snapshots: list[dict[str, int | bool]] = []
    busy_left = 0
    queue = [(line, index == len(frame) - 1) for frame in frames for index, line in enumerate(frame)]
    waiting = False  # a last line went in and its frame has not been handed over yet
    clock = 0
    while len(snapshots) < len(frames):
        clock += 1
        assert clock < 100_000, f"{len(snapshots)} of {len(frames)} frames after {clock} clocks"
        handover = int(dut.handover.value)
        if int(dut.finaliser_start.value):
            snapshots.append(snapshot(dut, width))
            busy_left = int(rng.choice([0, 1, 5, int(rng.integers(0, 300))]))
        dut.finaliser_busy.value = int(busy_left > 0)
        busy_left = max(0, busy_left - 1)
        if handover:
            waiting = False
        # With SUMS_LATENCY > 0 the line chosen now has its sums driven later, so the first
        # line after a frame's end arrives after the handover clock (the datapath bench covers
        # arrival in the handover clock itself).
        chosen: tuple[Line | None, bool] = (None, False)
        if queue and not waiting and rng.random() < 0.85:
            chosen = queue.pop(0)
            waiting = chosen[1]
        drive_side(dut, *chosen, idle_pixels=int(rng.integers(0, 22)))
        drive_sums(dut, sums_later.shift(chosen[0]))
        await FallingEdge(dut.clk)
    for index, (frame, got) in enumerate(zip(frames, snapshots, strict=True)):
        want = expected(frame, width)
        assert got == want, f"frame {index} ({len(frame)} lines): RTL {got}, model {want}"
    overflowed = sum(bool(s["overflow"]) for s in snapshots)
    dut._log.info("%d frames, %d of them overflowed", len(frames), overflowed)
    if width <= 12:
        assert overflowed, "no frame reached the overflow at this width"


def snapshot(dut: object, pixel_width: int) -> dict[str, int | bool]:
    """The snapshot's fields, unpacked from snap_totals, and the frame's flags."""
    return {**unpack_totals(int(dut.snap_totals.value), pixel_width), "proto": bool(int(dut.snap_proto_error.value)),
            "overflow": bool(int(dut.snap_overflow.value))}


@cocotb.test(timeout_time=200, timeout_unit="ms")
async def reset_in_every_clock_of_a_frame(dut: object) -> None:
    """A one-clock rst in each clock of a frame A (before its first line to after its handover),
    then a frame B: B's snapshot is B's lines alone, and A gives none after the reset."""
    width = int(bench_params().get("PIXEL_WIDTH", 24))
    rng, _ = bench_rng(64)
    sums_later = LaterSums(int(bench_params().get("SUMS_LATENCY", 0)))
    dut.finaliser_busy.value = 0
    drive_side(dut, None)
    drive_sums(dut, None)
    await start_clock_and_reset(dut)
    # Lines that differ from each other, so a leaked line changes B's sums.
    frame_a = [Line(21, [100 + 7 * k + c for c in range(len(CHANNELS))], (k % 22, (3 * k) % 22), False) for k in range(12)]
    frame_b = random_frame(rng, 4)
    for offset in range(len(frame_a) + 12):
        snapshots: list[dict[str, int | bool]] = []
        schedule = [(line, index == len(frame_a) - 1) for index, line in enumerate(frame_a)]
        sums_later.clear()
        for clock in range(offset + 1):
            chosen = schedule[clock] if clock < len(schedule) else (None, False)
            if clock == offset:
                chosen = (None, False)  # the source is reset with the block
            drive_side(dut, *chosen)
            drive_sums(dut, sums_later.shift(chosen[0]))
            dut.rst.value = int(clock == offset)
            await FallingEdge(dut.clk)
            if clock < offset and int(dut.finaliser_start.value):
                snapshots.append(snapshot(dut, width))
        dut.rst.value = 0
        drive_side(dut, None)
        drive_sums(dut, None)
        await FallingEdge(dut.clk)
        queue = [(line, index == len(frame_b) - 1) for index, line in enumerate(frame_b)]
        sums_later.clear()
        after: list[dict[str, int | bool]] = []
        for _ in range(40):
            if int(dut.finaliser_start.value):
                after.append(snapshot(dut, width))
            chosen = queue.pop(0) if queue else (None, False)
            drive_side(dut, *chosen)
            drive_sums(dut, sums_later.shift(chosen[0]))
            await FallingEdge(dut.clk)
        assert snapshots in ([], [expected(frame_a, width)]), f"rst {offset} clocks into A: A's snapshot {snapshots}"
        assert after == [expected(frame_b, width)], f"rst {offset} clocks into A: after it {after}, want B alone"


@pytest.mark.parametrize("sim", SIMULATORS)
@pytest.mark.parametrize(("clearing", "sums_latency"), [(0, 0), (0, 1), (0, 5), (1, 0), (1, 1)])
@pytest.mark.parametrize("width", [10, 24])
def test_frame_acc(sim: str, clearing: int, sums_latency: int, width: int) -> None:
    run("predstereo_frame_acc", __file__, sim, {"CLEARING": clearing, "SUMS_LATENCY": sums_latency, "PIXEL_WIDTH": width,
                                               "LINE_WIDTH": 13, "COUNT_WIDTH": 6})
