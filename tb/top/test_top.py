# SPDX-License-Identifier: Apache-2.0
"""predstereo_top in a pyuvm environment: random traffic and reprogramming,
protocol errors, soft reset mid-frame, sustained throughput, and tree writes
landing at each clock around the predictor's two sampling edges."""

from __future__ import annotations

import cocotb
import numpy as np
import pytest
import pyuvm
from cocotb.triggers import FallingEdge
from predstereo import regmap
from predstereo.builds import reader_first_beat, reader_issue_ahead, sram_top_parameters, top_parameters
from predstereo.constants import FEATURE_NAMES, TEXTURE_NAMES
from predstereo.export import confidence_features_for, confidence_tree, selection_tree
from predstereo.features import stream_features
from predstereo.runners.gls import run_gate_level
from predstereo.stream import Stream, pack_pair
from predstereo.tb.common import append_summary, bench_params, cycle
from predstereo.tb.stimulus import PROTOCOL_ERRORS, bench_rng, random_image, with_protocol_error
from predstereo.tb.support import ICARUS_SLOW, run
from predstereo.tb.top import tree_writes
from predstereo.toolcheck import missing_synth
from predstereo.treefiles import TreePair
from pyuvm import uvm_sequence, uvm_test
from sklearn.tree import DecisionTreeClassifier, DecisionTreeRegressor
from top_env import FrameItem, RegItem, TopEnv, bench_timing, sram_front, stream_tready, texture_build

KINDS = ("random", "mixed", "dark", "black", "white")
# Simulated time a test may take: about 10x the longest (RandomTrafficTest, ~0.2 ms), so a hang
# fails in seconds on Verilator (minutes on Icarus) instead of running on.
TEST_TIMEOUT_MS = 2


def random_frame(rng: np.random.Generator, max_pixels: int = 3000) -> Stream:
    h = int(rng.integers(1, 40))
    w = int(rng.integers(1, max(2, max_pixels // h)))
    kind = str(rng.choice(KINDS))
    scale = rng.uniform(0.05, 1.0)  # spreads brightness, so trees see varied features
    left, right = (np.clip(random_image(rng, h, w, kind) * scale, 0, 255).astype(np.uint8) for _ in range(2))
    return pack_pair(left, right, filler=rng)


def frame_vectors(streams: list[Stream]) -> np.ndarray:
    """Each frame's features as the build's trees see them: the paper's four, and T_L, T_R in a TEXTURE = 1 build."""
    feats = [stream_features(s)[0] for s in streams]
    return np.array([f.vector() + (f.texture() if texture_build() else ()) for f in feats], np.int64)


def tree_features() -> tuple[str, ...]:
    return tuple(FEATURE_NAMES) + (tuple(TEXTURE_NAMES) if texture_build() else ())


def fitted_tree_pair(rng: np.random.Generator, streams: list[Stream]) -> TreePair:
    """Trees fitted to these very frames with random labels, so the frames spread over many leaves (with
    TEXTURE = 1 on all six features, so the trees test T_L and T_R as well)."""
    x = frame_vectors(streams)
    x = np.concatenate([x, x + rng.integers(-3, 4, x.shape)]).clip(0, (1 << 20) - 1)
    label = rng.integers(0, 2, len(x))
    if label.min() == label.max():
        label[0] ^= 1
    sel = DecisionTreeClassifier(max_depth=5, random_state=int(rng.integers(1000))).fit(x, label)
    conf = DecisionTreeRegressor(max_depth=5, random_state=0).fit(np.column_stack([x, sel.predict(x)]), rng.uniform(0, 100, len(x)))
    names = tree_features()
    return TreePair(selection_tree(sel, features=names), confidence_tree(conf, features=confidence_features_for(names)))


class FrameSeq(uvm_sequence):
    """Frames in order; each gets tvalid gaps with probability `idle`, for a random half of
    them (every one with `gaps_always`)."""

    def __init__(self, name: str, streams: list[Stream], kinds: list[str] | None = None, idle: float = 0.0, seed: int = 0,
                 gaps_always: bool = False) -> None:
        super().__init__(name)
        self.streams, self.kinds, self.idle, self.seed = streams, kinds or ["clean"] * len(streams), idle, seed
        self.gaps_always = gaps_always

    async def body(self) -> None:
        rng = np.random.default_rng(self.seed)
        for index, (stream, kind) in enumerate(zip(self.streams, self.kinds, strict=True)):
            idle = self.idle if self.gaps_always else float(rng.choice([0.0, self.idle]))
            item = FrameItem(f"frame{index}", stream, kind, idle, int(rng.integers(1 << 30)))
            await self.start_item(item)
            await self.finish_item(item)


class RegSeq(uvm_sequence):
    """Register accesses; `gaps` idle clocks before each (to land them at random times)."""

    def __init__(self, name: str, accesses: list[tuple[int, int | None]], gaps: list[int] | None = None) -> None:
        super().__init__(name)
        self.accesses, self.gaps = accesses, gaps or [0] * len(accesses)
        self.items: list[RegItem] = []

    async def body(self) -> None:
        for (address, data), gap in zip(self.accesses, self.gaps, strict=True):
            for _ in range(gap):
                await cocotb.triggers.FallingEdge(cocotb.top.clk)
            item = RegItem("reg", address, data)
            await self.start_item(item)
            await self.finish_item(item)
            self.items.append(item)


class TopTest(uvm_test):
    """Common set-up; subclasses write `scenario`."""

    def build_phase(self) -> None:
        self.env = TopEnv("env", self)

    async def run_phase(self) -> None:
        self.raise_objection()
        started = cycle()  # every test of the module runs in one simulation, one after the other
        await self.env.reset()
        await self.scenario()
        await self.env.quiet()
        self.clocks = cycle() - started
        self.drop_objection()

    async def registers(self, accesses: list[tuple[int, int | None]]) -> list[RegItem]:
        seq = RegSeq("regs", accesses)
        await seq.start(self.env.apb_seqr)
        return seq.items

    async def read(self, address: int) -> int:
        return (await self.registers([(address, None)]))[0].rdata

    async def scenario(self) -> None:
        raise NotImplementedError

    def check_phase(self) -> None:
        matched = self.env.scoreboard.outcome.matched
        assert matched, "no frame was checked"

    def report_phase(self) -> None:
        latencies = [m.result.cycle - m.frame.last for m in self.env.scoreboard.outcome.matched]
        append_summary({"test": type(self).__name__, "frames": self.env.axis_driver.frames_sent, "clocks": self.clocks,
                        "max_latency": max(latencies, default=0), "coverage": self.env.coverage.report()})


@pyuvm.test(timeout_time=TEST_TIMEOUT_MS, timeout_unit="ms")
class RandomTrafficTest(TopTest):
    """Random frames with random tvalid gaps, back to back, while new trees and CONF_MIN land at random clocks."""

    async def scenario(self) -> None:
        rng, seed = bench_rng(71)
        self.logger.info(f"seed {seed}")
        streams = [random_frame(rng) for _ in range(30)] + [random_frame(rng, 21) for _ in range(4)]
        trees = [fitted_tree_pair(rng, streams) for _ in range(3)]
        # CONF_MIN equal to leaf confidences, so that low_conf is tested at its boundary.
        await self.registers([*tree_writes(trees[0]), (regmap.CONF_MIN, self.boundary_conf_min(trees[0], streams))])
        frames = FrameSeq("frames", streams, idle=0.3, seed=int(rng.integers(1 << 30)))
        accesses, gaps = [], []
        for tree in trees[1:]:
            writes = [*tree_writes(tree), (regmap.CONF_MIN, self.boundary_conf_min(tree, streams))]
            accesses += writes
            gaps += [int(rng.integers(200, 1500))] + [0] * (len(writes) - 1)
        reprogram = RegSeq("reprogram", accesses, gaps)
        cocotb.start_soon(reprogram.start(self.env.apb_seqr))
        await frames.start(self.env.frame_seqr)
        self.random_trees = len(trees)

    @staticmethod
    def boundary_conf_min(tree: TreePair, streams: list[Stream]) -> int:
        from predstereo.predictor import predict

        feats = [stream_features(s)[0] for s in streams]
        x = np.array([f.vector() for f in feats])
        texture = np.array([f.texture() for f in feats]) if texture_build() else None
        return int(np.median(predict(tree, x, texture=texture).confidence))

    def check_phase(self) -> None:
        super().check_phase()
        coverage = self.env.coverage
        assert len(coverage.labels) == 2, f"both labels should be reached: {dict(coverage.labels)}"
        assert len(coverage.sel_leaves) >= 4, f"too few selection leaves reached: {dict(coverage.sel_leaves)}"


@pyuvm.test(timeout_time=TEST_TIMEOUT_MS, timeout_unit="ms")
class ProtocolErrorTest(TopTest):
    """Every protocol error, each followed by a clean frame; STATUS shows the sticky bit and clears by W1C."""

    async def scenario(self) -> None:
        rng, _ = bench_rng(72)
        streams, kinds = [], []
        for kind in PROTOCOL_ERRORS:
            streams.append(with_protocol_error(random_frame(rng, 600), kind, rng))
            kinds.append(kind)
            streams.append(random_frame(rng, 600))
            kinds.append("clean")
        await FrameSeq("frames", streams, kinds).start(self.env.frame_seqr)
        await self.env.quiet()
        status = await self.read(regmap.STATUS)
        assert status & regmap.STATUS_PROTO and status & regmap.STATUS_READY, f"STATUS {status:#x}"
        assert not status & regmap.STATUS_OVERFLOW
        await self.registers([(regmap.STATUS, regmap.STATUS_PROTO | regmap.STATUS_READY)])
        assert await self.read(regmap.STATUS) == 0
        assert await self.read(regmap.FRAME_COUNT) == len(streams)

    def check_phase(self) -> None:
        super().check_phase()
        kinds = self.env.coverage.kinds
        assert set(kinds) == {*PROTOCOL_ERRORS, "clean"}, f"error kinds covered: {dict(kinds)}"
        flagged = [m.result.error for m in self.env.scoreboard.outcome.matched]
        assert flagged == [True, False] * len(PROTOCOL_ERRORS)


@pyuvm.test(timeout_time=TEST_TIMEOUT_MS, timeout_unit="ms")
class SoftResetTest(TopTest):
    """Soft reset mid-frame and with results pending: the cut frames give no result, later frames are clean."""

    async def scenario(self) -> None:
        rng, _ = bench_rng(73)
        long_frame = random_frame(rng, 20000)
        frames = FrameSeq("frames", [random_frame(rng, 400), long_frame] + [random_frame(rng) for _ in range(3)])
        reset = RegSeq("soft_reset", [(regmap.CONF_MIN, 77), (regmap.CTRL, regmap.CTRL_ENABLE | regmap.CTRL_SOFT_RESET)],
                       [40, 250])
        cocotb.start_soon(reset.start(self.env.apb_seqr))
        await frames.start(self.env.frame_seqr)
        await self.env.quiet()
        # Between frames, with one result still in flight.
        await FrameSeq("more", [random_frame(rng, 300)]).start(self.env.frame_seqr)
        await self.registers([(regmap.CTRL, regmap.CTRL_ENABLE | regmap.CTRL_SOFT_RESET)])
        await FrameSeq("after", [random_frame(rng, 300) for _ in range(2)]).start(self.env.frame_seqr)
        await self.env.quiet()
        assert await self.read(regmap.CONF_MIN) == 77, "soft reset keeps the configuration"
        assert await self.read(regmap.FRAME_COUNT) == 2, "FRAME_COUNT restarts at a soft reset"

    def check_phase(self) -> None:
        super().check_phase()
        dropped = self.env.scoreboard.outcome.dropped
        assert len(dropped) >= 2, f"expected frames cut by the soft resets, got {len(dropped)}"


@pyuvm.test(timeout_time=TEST_TIMEOUT_MS, timeout_unit="ms")
class ThroughputTest(TopTest):
    """Frames longer than the finaliser's run (262+ beats) with a source that never idles: one beat every clock, across frames.
    Through the SRAM front end: one beat every clock inside a frame; between frames, the driver's three APB
    writes (2 clocks each), its start in the clock after them, and the reader's own clocks from a start to
    its first beat (top_build.reader_first_beat, which tb/sram_reader checks)."""

    SRAM_SETUP_CLOCKS = 3 * 2

    async def scenario(self) -> None:
        rng, _ = bench_rng(74)
        streams = [pack_pair(*(random_image(rng, 50, 110 + 7 * i, "mixed") for _ in range(2))) for i in range(4)]
        await FrameSeq("frames", streams).start(self.env.frame_seqr)
        source = self.env.axis_driver.source
        handshakes = np.array(source.handshakes)
        assert source.stall_cycles == 0
        if not sram_front():
            assert np.all(np.diff(handshakes) == 1), "the source never idles, so every clock must take a beat"
            return
        ends = np.cumsum([len(s) for s in streams])
        for first, end in zip([0, *ends[:-1]], ends, strict=True):
            assert np.all(np.diff(handshakes[first:end]) == 1), "the reader must hand over a beat every clock inside a frame"
        gaps = [int(handshakes[end] - handshakes[end - 1]) for end in ends[:-1]]
        params = bench_params()
        expected = self.SRAM_SETUP_CLOCKS + reader_first_beat(int(params["READ_LATENCY"]), reader_issue_ahead(str(params["PROFILE"])))
        assert gaps == [expected] * len(gaps), f"clocks from a frame's last beat to the next one's first: {gaps}, expected {expected}"


@pyuvm.test(timeout_time=TEST_TIMEOUT_MS, timeout_unit="ms")
class PassTimingTest(TopTest):
    """One tree word changes at each clock of a window around a pass's sampling edge, frame
    after frame: every result must match the scoreboard, which reads each root as the build's
    timing says (predstereo.timing), and the window must see both trees (so a lag or the
    latency off by one clock cannot pass)."""

    SWEEP = range(-3, 3)
    ALWAYS_LEFT = (1 << 20) - 1  # root threshold: every B_L goes left; 0 sends any B_L > 0 right

    async def scenario(self) -> None:
        rng, _ = bench_rng(75)
        # Two stumps: below the root every node tests B_L > 0 (right), so the root alone
        # decides: selection label 0 / 1, confidence 10 / 90.
        stumps = [(regmap.SEL_NODE + 4 * i, 0) for i in range(31)] + [(regmap.CONF_NODE + 4 * i, 0) for i in range(31)]
        stumps += [(regmap.SEL_LEAF + 4 * j, int(j >= 16)) for j in range(32)]
        stumps += [(regmap.CONF_LEAF + 4 * j, 90 if j >= 16 else 10) for j in range(32)]
        await self.registers(stumps)
        timing = bench_timing()
        for root, lag in zip((regmap.SEL_NODE, regmap.CONF_NODE), timing.root_lags, strict=True):
            for offset in self.SWEEP:
                await self.registers([(regmap.SEL_NODE, self.ALWAYS_LEFT), (regmap.CONF_NODE, self.ALWAYS_LEFT)])
                stream = pack_pair(*(random_image(rng, 40, 30, "random") for _ in range(2)))
                await FrameSeq("frame", [stream]).start(self.env.frame_seqr)
                edge = self.env.axis_driver.source.handshakes[-1] + timing.latency - lag
                # An APB write is logged two falling edges after it starts.
                while cycle() < edge + offset - 2:
                    await FallingEdge(cocotb.top.clk)
                await self.registers([(root, 0)])
                await self.env.quiet()

    def check_phase(self) -> None:
        super().check_phase()
        matched = self.env.scoreboard.outcome.matched
        count = len(self.SWEEP)
        assert len(matched) == 2 * count, f"{len(matched)} results for {2 * count} frames"
        labels = {m.result.label for m in matched[:count]}
        confidences = {m.result.confidence for m in matched[count:]}
        assert labels == {0, 1}, f"the selection window saw only labels {labels}"
        assert confidences == {10, 90}, f"the confidence window saw only confidences {confidences}"


@pyuvm.test(timeout_time=TEST_TIMEOUT_MS, timeout_unit="ms")
class SoftResetEdgeTest(TopTest):
    """A soft reset at each clock of a window around the clock a frame's result leaves: before
    it, the result is dropped; after it, the result comes out. The window must see both, so a
    result that slips out in the soft reset's own clock cannot pass."""

    SWEEP = range(-4, 3)

    async def scenario(self) -> None:
        rng, _ = bench_rng(78)
        for offset in self.SWEEP:
            stream = pack_pair(*(random_image(rng, 30, 30, "random") for _ in range(2)))
            await FrameSeq("frame", [stream]).start(self.env.frame_seqr)
            edge = self.env.axis_driver.source.handshakes[-1] + bench_timing().latency
            while cycle() < edge + offset - 2:  # an APB write is logged two falling edges after it starts
                await FallingEdge(cocotb.top.clk)
            await self.registers([(regmap.CTRL, regmap.CTRL_ENABLE | regmap.CTRL_SOFT_RESET)])
            await self.env.quiet()

    def check_phase(self) -> None:
        outcome = self.env.scoreboard.outcome
        assert outcome.matched and outcome.dropped, f"{len(outcome.matched)} results, {len(outcome.dropped)} dropped"
        assert len(outcome.matched) + len(outcome.dropped) == len(self.SWEEP)


@pyuvm.test(timeout_time=TEST_TIMEOUT_MS, timeout_unit="ms")
class LabelFeatureTest(TopTest):
    """Feature 4 in both banks: it reads 0 in the selection pass and the label in the
    confidence pass. The selection root tests it (so it must always go left), the confidence
    root tests it too (label 0: 11, label 1: 91); frames alternate between labels, so a
    selection pass that saw the previous frame's label would go right and give the wrong one.
    The confidences are odd: a label register that followed the tree's output outside pass 1's
    end would read bit 0 of the last confidence (1) in the next selection pass."""

    BRIGHT = 100_000  # B_L threshold between the dark and the random frames

    async def scenario(self) -> None:
        rng, _ = bench_rng(76)
        sel = [(regmap.SEL_NODE + 4 * i, 0) for i in range(31)]
        sel[0] = (regmap.SEL_NODE, 4 << 20)              # root: feature 4 > 0 goes right
        sel[1] = (regmap.SEL_NODE + 4, self.BRIGHT)      # left child: B_L > BRIGHT goes right
        # Leaves 0..7: B_L low, label 0; 8..15: B_L high, label 1; 16..31 (root went
        # right, which must never happen): 1, so a dark frame would come out as label 1.
        sel += [(regmap.SEL_LEAF + 4 * j, int(j >= 8)) for j in range(32)]
        conf = [(regmap.CONF_NODE + 4 * i, 0) for i in range(31)]
        conf[0] = (regmap.CONF_NODE, 4 << 20)
        conf += [(regmap.CONF_LEAF + 4 * j, 91 if j >= 16 else 11) for j in range(32)]
        await self.registers(sel + conf)
        kinds = ["random", "dark"] * 3
        streams = [pack_pair(*(random_image(rng, 40, 30, kind) for _ in range(2))) for kind in kinds]
        await FrameSeq("frames", streams).start(self.env.frame_seqr)

    def check_phase(self) -> None:
        super().check_phase()
        results = [(m.result.label, m.result.confidence) for m in self.env.scoreboard.outcome.matched]
        assert results == [(1, 91), (0, 11)] * 3, f"labels and confidences {results}"


@pyuvm.test(timeout_time=TEST_TIMEOUT_MS, timeout_unit="ms")
class ControlTest(TopTest):
    """The top's control paths the other tests leave alone: irq follows STATUS.ready while
    CTRL.irq_enable is set and clears by W1C; CTRL.enable = 0 holds tready low with a frame
    waiting, which then goes through whole; an unmapped address answers pslverr and reads 0."""

    HELD_CLOCKS = 40
    BUSY_READS = 12  # APB reads take 2 clocks each: well inside the frame's first beats

    async def scenario(self) -> None:
        rng, _ = bench_rng(77)
        top = cocotb.top
        await self.registers([(regmap.CTRL, regmap.CTRL_ENABLE | regmap.CTRL_IRQ_ENABLE)])
        await FrameSeq("first", [random_frame(rng, 300)]).start(self.env.frame_seqr)
        await self.env.quiet()
        assert int(top.irq.value) == 1, "irq should follow STATUS.ready with irq_enable set"
        await self.registers([(regmap.STATUS, regmap.STATUS_READY)])
        assert int(top.irq.value) == 0, "W1C of STATUS.ready should drop irq"
        await self.registers([(regmap.CTRL, regmap.CTRL_IRQ_ENABLE)])  # enable 0
        held = cocotb.start_soon(FrameSeq("held", [random_frame(rng, 300)]).start(self.env.frame_seqr))
        for _ in range(self.HELD_CLOCKS):
            await FallingEdge(top.clk)
            assert int(stream_tready().value) == 0, "tready must stay low while CTRL.enable is 0"
        await self.registers([(regmap.CTRL, regmap.CTRL_ENABLE)])
        await held
        await self.env.quiet()
        assert int(top.irq.value) == 0, "irq must stay low with irq_enable clear"
        # STATUS.busy while a frame is open, also in the clocks its source idles.
        taken = len(self.env.axis_driver.source.handshakes)
        gappy = cocotb.start_soon(FrameSeq("gappy", [random_frame(rng, 3000)], idle=0.8, gaps_always=True).start(self.env.frame_seqr))
        while len(self.env.axis_driver.source.handshakes) == taken:  # until the frame's first beat is in
            await FallingEdge(top.clk)
        reads = await self.registers([(regmap.STATUS, None)] * self.BUSY_READS)
        assert all(r.rdata & regmap.STATUS_BUSY for r in reads), f"STATUS mid-frame: {[hex(r.rdata) for r in reads]}"
        await gappy
        await self.env.quiet()
        # 0x030-0x038 are unmapped in predstereo_top alone; predstereo_sram_top maps them (SramControlTest).
        # 0x040-0x048 are unmapped in a TEXTURE = 0 build; TextureTest reads them in a TEXTURE = 1 one.
        texture_words = () if texture_build() else (regmap.FEATURE5, regmap.FEATURE6, regmap.CAPS)
        for address in (*(() if sram_front() else (0x030, 0x038)), *texture_words, 0x03C, 0x04C, 0x0FC, 0x300, 0xFFC, 0x101):
            item = (await self.registers([(address, None)]))[0]
            assert item.error and item.rdata == 0, f"{address:#05x}: pslverr {item.error}, rdata {item.rdata:#x}"

    def check_phase(self) -> None:
        super().check_phase()
        assert len(self.env.scoreboard.outcome.matched) == 3


@pyuvm.test(timeout_time=TEST_TIMEOUT_MS, timeout_unit="ms")
class TextureTest(TopTest):
    """Tree slots 5 and 6 (SPEC section 8). The selection root tests T_L and the confidence root T_R,
    with thresholds between a flat frame's and a noisy one's: a TEXTURE = 1 build must tell them apart
    (flat: label 0, confidence 20; noisy: label 1, 80) and show the model's T in FEATURE5 and FEATURE6, and
    CAPS = 1; a TEXTURE = 0 build reads both slots as 0, so every frame goes left (label 0, 20)."""

    async def scenario(self) -> None:
        rng, _ = bench_rng(81)
        flat = np.full((20, 40, 3), 90, np.uint8)
        frames = [pack_pair(flat, flat), pack_pair(random_image(rng, 20, 40, "random"), random_image(rng, 20, 40, "random"))]
        self.expected_t = [stream_features(f)[0].texture() for f in frames]
        threshold = (self.expected_t[0][0] + self.expected_t[1][0]) // 2
        sel = [(regmap.SEL_NODE + 4 * i, (1 << 20) - 1) for i in range(31)]  # below the root: always left
        sel[0] = (regmap.SEL_NODE, (5 << 20) | threshold)
        sel += [(regmap.SEL_LEAF + 4 * j, int(j >= 16)) for j in range(32)]
        conf = [(regmap.CONF_NODE + 4 * i, (1 << 20) - 1) for i in range(31)]
        conf[0] = (regmap.CONF_NODE, (6 << 20) | threshold)
        conf += [(regmap.CONF_LEAF + 4 * j, 80 if j >= 16 else 20) for j in range(32)]
        await self.registers(sel + conf)
        self.seen: list[tuple[int, int]] = []
        self.caps: tuple[bool, int] = (False, 0)
        for frame in frames:
            await FrameSeq("frame", [frame]).start(self.env.frame_seqr)
            await self.env.quiet()
            items = await self.registers([(regmap.FEATURE5, None), (regmap.FEATURE6, None)])
            self.seen.append((items[0].rdata, items[1].rdata))
        caps = (await self.registers([(regmap.CAPS, None)]))[0]
        self.caps = (caps.error, caps.rdata)

    def check_phase(self) -> None:
        super().check_phase()
        results = [(m.result.label, m.result.confidence) for m in self.env.scoreboard.outcome.matched]
        if texture_build():
            assert self.expected_t[0] < self.expected_t[1], f"the flat frame's T {self.expected_t} is not the lower"
            assert results == [(0, 20), (1, 80)], f"labels and confidences {results}"
            assert self.seen == self.expected_t, f"FEATURE5, FEATURE6 {self.seen}, model {self.expected_t}"
            assert self.caps == (False, regmap.CAPS_TEXTURE), f"CAPS: pslverr, rdata {self.caps}"
        else:
            assert results == [(0, 20), (0, 20)], f"slots 5 and 6 must read 0: {results}"
            assert self.seen == [(0, 0), (0, 0)] and self.caps == (True, 0), f"0x040-0x048 {self.seen}, CAPS {self.caps}"


@pyuvm.test(timeout_time=TEST_TIMEOUT_MS, timeout_unit="ms", skip=not sram_front())
class SramControlTest(TopTest):
    """What predstereo_sram_top adds (SPEC 7): the SRAM registers (ADDR_WIDTH bits, no pslverr, 0x03C still
    unmapped), frames started by CTRL bit 3 instead of the pin, starts while busy (pin and CTRL) ignored and
    flagged in STATUS bit 5 while bit 4 shows the reader busy, SRAM_LINES = 0 reading nothing, and a soft
    reset clearing bit 5 but keeping the SRAM registers."""

    async def scenario(self) -> None:
        rng, _ = bench_rng(80)
        top, driver = cocotb.top, self.env.axis_driver
        width_mask = (1 << int(bench_params()["ADDR_WIDTH"])) - 1
        for address in (regmap.SRAM_LEFT_BASE, regmap.SRAM_RIGHT_BASE, regmap.SRAM_LINES):
            write, read = await self.registers([(address, 0xFFFF_FFFF), (address, None)])
            assert not write.error and not read.error and read.rdata == width_mask, f"{address:#05x}: {read.rdata:#x}"
        assert (await self.registers([(0x03C, None)]))[0].error, "0x03C must stay unmapped"
        driver.source.ctrl_for_start = regmap.CTRL_ENABLE
        await FrameSeq("by_ctrl", [random_frame(rng, 600) for _ in range(2)]).start(self.env.frame_seqr)
        driver.source.ctrl_for_start = None
        # Starts while a long frame is read.
        long_frame = pack_pair(*(random_image(rng, 100, 150, "mixed") for _ in range(2)))  # 715 lines
        taken = len(driver.source.handshakes)
        long = cocotb.start_soon(FrameSeq("long", [long_frame]).start(self.env.frame_seqr))
        await self.until_beat(taken)
        status = await self.read(regmap.STATUS)
        assert status & regmap.STATUS_READER_BUSY and not status & regmap.STATUS_START_IGNORED, f"STATUS {status:#x}"
        top.frame_start.value = 1
        await FallingEdge(top.clk)
        top.frame_start.value = 0
        status = await self.read(regmap.STATUS)
        assert status & regmap.STATUS_START_IGNORED, f"a start by the pin while busy: STATUS {status:#x}"
        await self.registers([(regmap.STATUS, regmap.STATUS_START_IGNORED)])
        assert not await self.read(regmap.STATUS) & regmap.STATUS_START_IGNORED, "W1C of STATUS bit 5"
        await self.registers([(regmap.CTRL, regmap.CTRL_ENABLE | regmap.CTRL_START)])
        assert await self.read(regmap.STATUS) & regmap.STATUS_START_IGNORED, "a start by CTRL while busy"
        await long
        await self.env.quiet()
        status = await self.read(regmap.STATUS)
        assert not status & regmap.STATUS_READER_BUSY and status & regmap.STATUS_START_IGNORED, f"STATUS {status:#x}"
        # SRAM_LINES = 0: a start reads nothing.
        await self.registers([(regmap.STATUS, regmap.STATUS_START_IGNORED), (regmap.SRAM_LINES, 0)])
        before = len(driver.source.handshakes)
        await self.registers([(regmap.CTRL, regmap.CTRL_ENABLE | regmap.CTRL_START)])
        for _ in range(20):
            await FallingEdge(top.clk)
            assert not int(top.frame_busy.value) and not int(top.sram_l_en.value), "SRAM_LINES = 0 must read nothing"
        assert len(driver.source.handshakes) == before and not await self.read(regmap.STATUS) & regmap.STATUS_START_IGNORED
        # A soft reset clears STATUS bit 5 and keeps the SRAM registers.
        await self.registers([(regmap.SRAM_LEFT_BASE, 0x123), (regmap.SRAM_LINES, 5)])
        one = pack_pair(*(random_image(rng, 40, 60, "random") for _ in range(2)))  # 115 lines
        taken = len(driver.source.handshakes)
        cocotb.start_soon(FrameSeq("one", [one]).start(self.env.frame_seqr))
        await self.until_beat(taken)
        await self.registers([(regmap.CTRL, regmap.CTRL_ENABLE | regmap.CTRL_START)])
        await self.env.quiet()
        left, lines = await self.read(regmap.SRAM_LEFT_BASE), await self.read(regmap.SRAM_LINES)
        assert await self.read(regmap.STATUS) & regmap.STATUS_START_IGNORED
        await self.registers([(regmap.CTRL, regmap.CTRL_ENABLE | regmap.CTRL_SOFT_RESET)])
        assert not await self.read(regmap.STATUS) & regmap.STATUS_START_IGNORED, "a soft reset clears STATUS bit 5"
        assert (await self.read(regmap.SRAM_LEFT_BASE), await self.read(regmap.SRAM_LINES)) == (left, lines), \
            "a soft reset keeps the SRAM registers"

    async def until_beat(self, taken: int) -> None:
        """Until the reader hands over a beat past the first `taken` (the new frame is being read)."""
        while len(self.env.axis_driver.source.handshakes) <= taken:
            await FallingEdge(cocotb.top.clk)

    def check_phase(self) -> None:
        super().check_phase()
        assert len(self.env.scoreboard.outcome.matched) == 4


@pyuvm.test(timeout_time=20, timeout_unit="ms", skip=not bench_params().get("SLOW_TOP"))
class OverflowTest(TopTest):
    """A frame of more than 2^24 pixels, the most N counts (SPEC 3): result_error and
    STATUS.overflow set, and the next frame clean. About 800,000 beats, so it runs only
    in test_top_overflow (-m slow; the datapath's 10-bit bench covers the same logic fast)."""

    async def scenario(self) -> None:
        rng, _ = bench_rng(79)
        side = 4097  # 4097 x 4097 = 16,785,409 pixels > 2^24 - 1
        big = np.full((side, side, 3), 40, np.uint8)
        await FrameSeq("frames", [pack_pair(big, big), random_frame(rng, 300)]).start(self.env.frame_seqr)
        await self.env.quiet()
        status = await self.read(regmap.STATUS)
        assert status & regmap.STATUS_OVERFLOW, f"STATUS {status:#x}"

    def check_phase(self) -> None:
        super().check_phase()
        assert [m.result.error for m in self.env.scoreboard.outcome.matched] == [True, False]


@pytest.mark.parametrize("sim", ["icarus", "verilator"])
def test_top(sim: str) -> None:
    run("predstereo_top", __file__, sim, top_parameters("LUT"))


@pytest.mark.parametrize("sim", ICARUS_SLOW)
def test_top_area_profile(sim: str) -> None:
    """The whole regression on the ASIC build: walk tree, no beat or line registers, clearing accumulators."""
    run("predstereo_top", __file__, sim, top_parameters("SERIAL", "AREA"))


def test_top_speed_profile_serial() -> None:
    """The default build (SPEED, SQUARER SERIAL), as make sim and make fpga build it."""
    run("predstereo_top", __file__, "verilator", top_parameters("SERIAL", "SPEED"))


@pytest.mark.parametrize(("sim", "profile"), [
    ("verilator", "SPEED"),
    ("verilator", "AREA"),
    pytest.param("icarus", "SPEED", marks=pytest.mark.slow),
    pytest.param("icarus", "AREA", marks=pytest.mark.slow),
])
def test_top_texture(sim: str, profile: str) -> None:
    """The whole regression on a TEXTURE = 1 build (SPEC section 8): six-feature trees, FEATURE5, FEATURE6 and CAPS."""
    run("predstereo_top", __file__, sim, {**top_parameters("SERIAL", profile), "TEXTURE": 1})


@pytest.mark.parametrize("sim", ICARUS_SLOW)
def test_top_sram_texture(sim: str) -> None:
    """predstereo_sram_top with TEXTURE = 1."""
    run("predstereo_sram_top", __file__, sim,
        {**sram_top_parameters("SERIAL", "SPEED", 1, addr_width=12), "TEXTURE": 1, "FRONT": "SRAM"})


# predstereo_sram_top: (simulator, READ_LATENCY, profile). ADDR_WIDTH 12 (4,096 lines) holds the
# longest frame of the regression twice and lets a frame cross the address wrap.
SRAM_BUILDS = [
    ("verilator", 1, "SPEED"),
    ("verilator", 2, "AREA"),
    pytest.param("icarus", 2, "SPEED", marks=pytest.mark.slow),
]


@pytest.mark.parametrize(("sim", "latency", "profile"), SRAM_BUILDS)
def test_top_sram(sim: str, latency: int, profile: str) -> None:
    """The whole regression through the SRAM front end: each frame written into a dual-port SRAM model,
    read by the block, gives the golden model's result (protocol-error lines too, passed on unchanged)."""
    run("predstereo_sram_top", __file__, sim, {**sram_top_parameters("SERIAL", profile, latency, addr_width=12), "FRONT": "SRAM"})


@pytest.mark.slow
def test_top_overflow() -> None:
    run("predstereo_top", __file__, "verilator", {**top_parameters("LUT"), "SLOW_TOP": 1}, testcase=["OverflowTest"])


@pytest.mark.skipif(missing_synth() is not None, reason=str(missing_synth()))
def test_top_gate_level_short() -> None:
    """Two tests of the regression on the synthesized netlist (make gls runs all of them on both simulators)."""
    tests, failed = run_gate_level("verilator", ["ProtocolErrorTest", "LabelFeatureTest"])
    assert (tests, failed) == (2, 0)


@pytest.mark.slow
@pytest.mark.skipif(missing_synth() is not None, reason=str(missing_synth()))
def test_top_gate_level_texture() -> None:
    """The regression's texture and error tests on a TEXTURE = 1 netlist."""
    tests, failed = run_gate_level("verilator", ["ProtocolErrorTest", "LabelFeatureTest", "TextureTest"], texture=1)
    assert (tests, failed) == (3, 0)


@pytest.mark.slow
@pytest.mark.skipif(missing_synth() is not None, reason=str(missing_synth()))
@pytest.mark.parametrize("sim", ["icarus", "verilator"])
def test_top_gate_level(sim: str) -> None:
    tests, failed = run_gate_level(sim)
    assert tests >= 6 and failed == 0
