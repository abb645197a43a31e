# SPDX-License-Identifier: Apache-2.0
"""Resets leave nothing behind: a soft reset (CTRL bit 2) or a one-clock `rst` in every clock of a
frame A, from before its first beat to after its result, then a frame B. B's PIXELS, FEATURE0-3
and result must be B's alone, in both profiles and through both front ends.

A is 50 full lines whose left lines differ (line k all grey 40 + 4k, the right view white), so
any line of A that leaked into B would change B's sums. B is 10 black lines (210 pixels, every
one dark). The tree loaded decides on exactly what a leak changes: the selection tree gives CNN
only for B_L = 0, the confidence tree 90 only for K_L at its full 2^19, and 20 (low_conf)
otherwise, so a leaked line turns B's (0, 90) into (1, 20).

The soft reset keeps the tree; `rst` reloads it from the init files, so the bench writes it
again after each `rst`. With `rst` the source is reset with the block (an AXI4-Stream reset
ends the transfer on both sides): the stream source stops sending A, and the SRAM reader,
reset too, stops reading it. In `make test` the reset clock runs in strides (STRIDE); in
`make test-all` it visits every clock.
"""

from __future__ import annotations

import cocotb
import numpy as np
import pytest
from cocotb.triggers import FallingEdge
from predstereo import regmap
from predstereo.builds import sram_top_parameters, top_parameters
from predstereo.features import stream_features
from predstereo.stream import Stream, pack_pair
from predstereo.tb.common import bench_params, cycle
from predstereo.tb.sram_front import SramFront
from predstereo.tb.support import run
from predstereo.tb.top import TopTB
from predstereo.timing import latency_bound, top_timing
from predstereo.tree import LEAF_SLOTS, NODE_SLOTS, CompleteTree
from predstereo.treefiles import TreePair

LINES_A, LINES_B, WIDTH = 50, 10, 21
DARK_FULL = 1 << 19


def frame_a() -> Stream:
    grey = (40 + 4 * np.arange(LINES_A, dtype=np.uint8))[:, None, None]
    left = np.broadcast_to(grey, (LINES_A, WIDTH, 3)).copy()
    return pack_pair(left, np.full_like(left, 255))


def frame_b() -> Stream:
    black = np.zeros((LINES_B, WIDTH, 3), np.uint8)
    return pack_pair(black, black)


def root_tree(feature: int, threshold: int, left: int, right: int) -> CompleteTree:
    """A tree whose root alone decides: leaves below its left child give `left`, the rest `right`."""
    node_feature = np.zeros(NODE_SLOTS, np.int64)
    node_threshold = np.zeros(NODE_SLOTS, np.int64)
    node_feature[0], node_threshold[0] = feature, threshold
    leaves = np.where(np.arange(LEAF_SLOTS) < LEAF_SLOTS // 2, left, right)
    return CompleteTree(node_feature, node_threshold, leaves)


# Selection: CNN (0) only for a frame with B_L = 0. Confidence: 90 only for K_L = 2^19 (every pixel dark).
TREES = TreePair(root_tree(0, 0, 0, 1), root_tree(1, DARK_FULL - 1, 20, 90))


class ResetBench:
    def __init__(self, dut: object) -> None:
        params = bench_params()
        self.dut = dut
        self.sram = params.get("FRONT") == "SRAM"
        self.tb = TopTB(dut, (int(params["READ_LATENCY"]), int(params["ADDR_WIDTH"])) if self.sram else None)
        self.kind = str(params["RESET"])
        self.stride = int(params.get("STRIDE", 1))
        profile = str(params.get("PROFILE", "SPEED"))
        self.latency, self.bound = top_timing(profile).latency, latency_bound(profile)

    async def start(self) -> None:
        await self.tb.start()
        await self.tb.load_tree(TREES)

    async def prepare(self, stream: Stream) -> None:
        """SRAM front end: the frame written into the SRAM and its place programmed (before the reset races it)."""
        if self.sram:
            front: SramFront = self.tb.source
            left, right = front.bases(len(stream))
            front.sram.write_frame(stream, left, right)
            await self.tb.program([(regmap.SRAM_LEFT_BASE, left), (regmap.SRAM_RIGHT_BASE, right),
                                   (regmap.SRAM_LINES, len(stream))])

    async def present(self, stream: Stream) -> None:
        """From now: the stream's beats offered one a clock, or the reader started."""
        if not self.sram:
            await self.tb.source.send(stream)
            return
        self.dut.frame_start.value = 1
        await FallingEdge(self.dut.clk)
        self.dut.frame_start.value = 0

    async def reset_at(self, clock: int, sending: cocotb.Task | None = None) -> int:
        """The reset, taking effect in `clock`; with `rst`, the stream source is reset too. Returns the
        last clock whose result belongs before the reset: the soft reset's own clock (the register file
        took that result a clock earlier, before the soft reset cleared it), or the clock before `rst`."""
        while cycle() < clock - (2 if self.kind == "soft" else 1):  # an APB write is logged two falling edges on
            await FallingEdge(self.dut.clk)
        if self.kind == "soft":
            await self.tb.apb.write(regmap.CTRL, regmap.CTRL_ENABLE | regmap.CTRL_SOFT_RESET)
            return cycle()
        if sending is not None and not self.sram:
            sending.cancel()
            self.dut.s_axis_tvalid.value = 0
            self.dut.s_axis_tlast.value = 0
        mark = cycle()
        self.dut.rst.value = 1
        await FallingEdge(self.dut.clk)
        self.dut.rst.value = 0
        return mark

    async def idle(self) -> None:
        """Until the front end has nothing left of A: the reader idle, the stream sent."""
        while self.sram and int(self.dut.frame_busy.value):
            await FallingEdge(self.dut.clk)

    async def registers(self) -> dict[str, int]:
        names = {"PIXELS": regmap.PIXELS, "FRAME_COUNT": regmap.FRAME_COUNT,
                 **{f"FEATURE{i}": regmap.FEATURE0 + 4 * i for i in range(4)}}
        return {name: await self.tb.apb.read(address) for name, address in names.items()}


def expected_result(stream: Stream) -> tuple[int, int]:
    features = stream_features(stream)[0]
    label = int(TREES.selection.evaluate(np.array(features.vector()))[0])
    x = np.array([*features.vector(), label])
    return label, int(TREES.confidence.evaluate(x)[0])


@cocotb.test(timeout_time=2000, timeout_unit="ms")
async def reset_in_every_clock_of_a_frame(dut: object) -> None:
    bench = ResetBench(dut)
    await bench.start()
    a, b = frame_a(), frame_b()
    want_b = stream_features(b)[0]
    assert expected_result(b) == (0, 90) and expected_result(a)[0] == 1, "the trees must tell B from a leak"
    offsets = range(-3, LINES_A + bench.latency + 4, bench.stride)
    for offset in offsets:
        await bench.prepare(a)
        # A's first beat is offered (or the reader started) at clock `start`; the reset lands
        # `offset` clocks later, or before it.
        start = cycle() + 3
        if offset < 0:
            mark = await bench.reset_at(start + offset)
            while cycle() < start - 1:
                await FallingEdge(dut.clk)
            await bench.present(a)
        else:
            while cycle() < start - 1:
                await FallingEdge(dut.clk)
            sending = cocotb.start_soon(bench.present(a))
            mark = await bench.reset_at(start + offset, sending)
            if not sending.done():
                await sending
        await bench.idle()
        if bench.kind == "rst":
            await bench.tb.load_tree(TREES)
        await bench.prepare(b)
        await bench.present(b)
        await bench.idle()
        # B's result comes `latency` clocks after its last beat at the earliest (behind A's run on the
        # finaliser, up to the proven bound); every earlier result is older. A little longer shows
        # that nothing follows it.
        due = bench.tb.source.handshakes[-1] + bench.latency
        # Counted only now: the monitor logs a result at the falling edge the reset returned on.
        before = sum(result.cycle <= mark for result in bench.tb.monitor.results)
        results = bench.tb.monitor.results
        while cycle() < due + bench.bound and not (len(results) > before and results[-1].cycle >= due):
            await FallingEdge(dut.clk)
        for _ in range(40):
            await FallingEdge(dut.clk)
        after = bench.tb.monitor.results[before:]
        where = f"{bench.kind} reset {offset} clocks after A's first beat"
        assert after, f"{where}: no result for B"
        got_b = (after[-1].label, after[-1].confidence, after[-1].low_conf)
        assert got_b == (0, 90, False), f"{where}: B's result {got_b}, B alone gives (0, 90, False)"
        registers = await bench.registers()
        want = {"PIXELS": want_b.N, **{f"FEATURE{i}": v for i, v in enumerate(want_b.vector())}}
        assert {k: registers[k] for k in want} == want, f"{where}: registers {registers}, B alone gives {want}"
        # A taken whole after the reset (a reset before its first beat) is the only other result allowed.
        assert len(after) <= 2, f"{where}: {len(after)} results after the reset"
        if len(after) == 2:
            assert (after[0].label, after[0].confidence) == expected_result(a), f"{where}: {after[0]} is not A's result"
        assert registers["FRAME_COUNT"] == len(after), f"{where}: FRAME_COUNT {registers['FRAME_COUNT']}, results after it {after}"
    dut._log.info("%s reset at %d offsets, B exact after each", bench.kind, len(offsets))


# (top, simulator, profile, READ_LATENCY or None for the stream front end)
BUILDS = [
    ("verilator", "SPEED", None),
    ("icarus", "SPEED", None),
    ("verilator", "AREA", None),
    ("verilator", "SPEED", 1),
    ("verilator", "SPEED", 2),
    ("verilator", "AREA", 2),
]
IDS = [f"{sim}-{profile.lower()}-{'stream' if lat is None else f'sram{lat}'}" for sim, profile, lat in BUILDS]


def build_parameters(profile: str, latency: int | None) -> tuple[str, dict[str, object]]:
    if latency is None:
        return "predstereo_top", top_parameters("SERIAL", profile)
    return "predstereo_sram_top", {**sram_top_parameters("SERIAL", profile, latency, addr_width=12), "FRONT": "SRAM"}


def strided(sim: str) -> int:
    return 23 if sim == "icarus" else 7


@pytest.mark.parametrize("kind", ["soft", "rst"])
@pytest.mark.parametrize(("sim", "profile", "latency"), BUILDS, ids=IDS)
def test_top_reset(sim: str, profile: str, latency: int | None, kind: str) -> None:
    """A strided sweep of the reset clock (make test)."""
    top, params = build_parameters(profile, latency)
    run(top, __file__, sim, {**params, "RESET": kind, "STRIDE": strided(sim)})


@pytest.mark.slow
@pytest.mark.parametrize("kind", ["soft", "rst"])
@pytest.mark.parametrize(("sim", "profile", "latency"), BUILDS, ids=IDS)
def test_top_reset_every_clock(sim: str, profile: str, latency: int | None, kind: str) -> None:
    top, params = build_parameters(profile, latency)
    run(top, __file__, sim, {**params, "RESET": kind, "STRIDE": 1})
