# SPDX-License-Identifier: Apache-2.0
"""pyuvm environment for predstereo_top, after pyuvm's TinyALU example.

Sequence items (frames and register accesses) go through two sequencers to
an AXI-Stream driver and an APB driver; a monitor publishes every result.
The scoreboard collects frames, register accesses and results with the
clock they happened at, and in check_phase replays them in order against
the golden model: the tree that decides a frame is the one in the
registers at the clocks the two predictor passes run, so register writes
may land anywhere, even mid-frame. A coverage subscriber counts leaves
reached, labels, error kinds and frame sizes.

With the bench parameter FRONT = "SRAM" the same environment runs on
predstereo_sram_top: the frame driver writes each frame into a dual-port SRAM
model and starts the reader (predstereo.tb.sram_front), and the handshakes it
records are those between the reader and predstereo_top.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field

import cocotb
import numpy as np
from cocotb.triggers import Event, FallingEdge
from predstereo import regmap
from predstereo.features import stream_features
from predstereo.paths import INIT_DIR
from predstereo.predictor import predict
from predstereo.regmodel import RegisterModel
from predstereo.stream import Stream
from predstereo.tb.apb import ApbMaster
from predstereo.tb.axis import StreamSource, never_idle, random_idle
from predstereo.tb.common import bench_params, start_clock_and_reset
from predstereo.tb.datapath import LATENCY_LIMIT, TEXTURE_LATENCY_LIMIT
from predstereo.tb.sram_front import SramFront
from predstereo.tb.stimulus import PROTOCOL_ERRORS
from predstereo.tb.top import Result, ResultMonitor
from predstereo.timing import TopTiming, top_timing
from predstereo.tree import CompleteTree
from predstereo.treefiles import TreePair, read_tree_files
from pyuvm import (
    uvm_analysis_port,
    uvm_component,
    uvm_driver,
    uvm_env,
    uvm_sequence,
    uvm_sequence_item,
    uvm_sequencer,
    uvm_subscriber,
    uvm_tlm_analysis_fifo,
)


def texture_build() -> bool:
    """The build has SPEC section 8's texture (TEXTURE = 1)."""
    return bool(int(bench_params().get("TEXTURE", 0)))


def latency_limit() -> int:
    return TEXTURE_LATENCY_LIMIT if texture_build() else LATENCY_LIMIT


def bench_timing() -> TopTiming:
    """When this build's passes read the registers (predstereo.timing), from its parameters."""
    params = bench_params()
    profile = str(params.get("PROFILE", "SPEED"))
    tree_pipe = params.get("TREE_PIPE")
    return top_timing(profile, params.get("TREE"), None if tree_pipe is None else int(tree_pipe), int(texture_build()))


def sram_front() -> bool:
    """The bench runs on predstereo_sram_top (frames through the SRAM reader)."""
    return bench_params().get("FRONT") == "SRAM"


def stream_tready() -> object:
    """predstereo_top's s_axis_tready, at the top level or behind the SRAM reader."""
    return cocotb.top.beat_tready if sram_front() else cocotb.top.s_axis_tready


def sampled_tree(registers_at: Callable[[int], RegisterModel], result_cycle: int, lags: tuple[int, ...],
                 which: str) -> CompleteTree:
    """The tree a pass saw: each depth's node slots as the registers held them when the pass
    read that depth, the leaves as they held them when it read its leaf. A walk reads one slot
    per depth, so this is exact for it; the parallel tree reads all at one clock."""
    banks = [getattr(registers_at(result_cycle - lag).trees, which) for lag in lags]
    feature, threshold = banks[0].node_feature.copy(), banks[0].node_threshold.copy()
    for depth, bank in enumerate(banks[:-1]):
        slots = slice((1 << depth) - 1, (2 << depth) - 1)
        feature[slots], threshold[slots] = bank.node_feature[slots], bank.node_threshold[slots]
    return CompleteTree(feature, threshold, banks[-1].leaf_value.copy())
# About the finaliser's run in clocks: shorter frames can make the stream wait (coverage bins only).
FINALISER_BEATS = 220


class FrameItem(uvm_sequence_item):
    def __init__(self, name: str, stream: Stream, kind: str = "clean", idle: float = 0.0, seed: int = 0) -> None:
        super().__init__(name)
        self.stream, self.kind, self.idle, self.seed = stream, kind, idle, seed

    def __str__(self) -> str:
        return f"{self.get_name()}: {len(self.stream)} beats, {self.kind}, idle {self.idle}"


class RegItem(uvm_sequence_item):
    def __init__(self, name: str, address: int, data: int | None = None) -> None:
        super().__init__(name)
        self.address, self.data = address, data
        self.rdata, self.error = 0, False

    def __str__(self) -> str:
        return f"{self.get_name()}: {'read' if self.data is None else f'write {self.data:#x}'} @{self.address:#05x}"


@dataclass
class SentFrame:
    item: FrameItem
    handshakes: list[int]
    stalls: int = 0  # clocks a beat waited with tready low
    gaps: bool = False  # the source idled between beats (a stream source only; the SRAM reader never does)

    @property
    def first(self) -> int:
        return self.handshakes[0]

    @property
    def last(self) -> int:
        return self.handshakes[-1]


@dataclass(frozen=True)
class Access:
    cycle: int
    address: int
    data: int | None


class AxisDriver(uvm_driver):
    """Frames into predstereo_top: as a stream, or (FRONT = "SRAM") through the SRAM and its reader."""

    def build_phase(self) -> None:
        self.ap = uvm_analysis_port("ap", self)
        self.sram = sram_front()
        self.source: StreamSource | SramFront | None = None if self.sram else StreamSource(cocotb.top)
        self.frames_sent = 0

    async def program(self, writes: list[tuple[int, int]]) -> None:
        """The SRAM registers, through the APB sequencer like every other access (so the log sees them)."""
        await RegWrites("sram_setup", writes).start(self.parent.apb_seqr)

    async def run_phase(self) -> None:
        await self.parent.reset_done.wait()
        if self.sram:
            params = bench_params()
            self.source = SramFront(cocotb.top, int(params["READ_LATENCY"]), int(params["ADDR_WIDTH"]), self.program,
                                    np.random.default_rng(int(params.get("SRAM_SEED", 5))))
        while True:
            item = await self.seq_item_port.get_next_item()
            start, stalls = len(self.source.handshakes), self.source.stall_cycles
            rng = np.random.default_rng(item.seed)
            if isinstance(self.source, SramFront):
                await self.source.send(item.stream)
            else:
                await self.source.send(item.stream, random_idle(rng, item.idle) if item.idle else never_idle())
            self.ap.write(SentFrame(item, self.source.handshakes[start:], self.source.stall_cycles - stalls,
                                    gaps=bool(item.idle) and not self.sram))
            self.frames_sent += 1
            self.seq_item_port.item_done()


class RegWrites(uvm_sequence):
    def __init__(self, name: str, writes: list[tuple[int, int]]) -> None:
        super().__init__(name)
        self.writes = writes

    async def body(self) -> None:
        for address, data in self.writes:
            item = RegItem("reg", address, data)
            await self.start_item(item)
            await self.finish_item(item)


class ApbDriver(uvm_driver):
    def build_phase(self) -> None:
        self.ap = uvm_analysis_port("ap", self)
        self.apb = ApbMaster(cocotb.top)

    async def run_phase(self) -> None:
        await self.parent.reset_done.wait()
        while True:
            item = await self.seq_item_port.get_next_item()
            item.rdata, item.error = await self.apb.transfer(item.address, item.data)
            if item.data is not None and not item.error:
                self.ap.write(Access(self.apb.log[-1][0], item.address, item.data))
            self.seq_item_port.item_done()


class ResultAgentMonitor(uvm_component):
    def build_phase(self) -> None:
        self.ap = uvm_analysis_port("ap", self)
        self.monitor = ResultMonitor(cocotb.top)
        self.monitor.listeners.append(self.ap.write)

    async def run_phase(self) -> None:
        await self.parent.reset_done.wait()
        await self.monitor.run()


@dataclass
class Matched:
    frame: SentFrame
    result: Result
    expected: Result
    sel_leaf: int
    conf_leaf: int
    error_kind: str
    conf_min: int


@dataclass
class Replay:
    matched: list[Matched] = field(default_factory=list)
    dropped: list[SentFrame] = field(default_factory=list)
    problems: list[str] = field(default_factory=list)
    events: Counter = field(default_factory=Counter)  # (coverpoint, bin): resets and where register writes landed


def replay(frames: list[SentFrame], accesses: list[Access], results: list[Result], initial: RegisterModel) -> Replay:
    """Pair frames with results in order, dropping those a soft reset killed, and predict each result."""
    out = Replay()
    timing = bench_timing()
    resets = [a.cycle for a in accesses if a.address == regmap.CTRL and a.data is not None and a.data & regmap.CTRL_SOFT_RESET]
    writes = sorted(accesses, key=lambda a: a.cycle)

    def registers_at(edge: int) -> RegisterModel:
        model = initial.snapshot()
        for access in writes:
            if access.cycle < edge:
                model.write(access.address, access.data or 0)
        return model

    pending = list(results)
    for frame in sorted(frames, key=lambda f: f.last):
        if any(frame.first <= w < frame.last for w in resets):
            out.dropped.append(frame)  # cut by a soft reset: the rest of it was discarded
            out.events["resets", "soft reset mid-frame"] += 1
            continue
        next_result = pending[0] if pending else None
        if any(frame.last <= w and (next_result is None or w < next_result.cycle) for w in resets):
            out.dropped.append(frame)  # finished, but a soft reset came before its result
            out.events["resets", "soft reset, result pending"] += 1
            continue
        if next_result is None:
            out.problems.append(f"no result for frame {frame.item.get_name()} (last beat at clock {frame.last})")
            continue
        result = pending.pop(0)
        features = stream_features(frame.item.stream)
        if len(features) != 1:
            out.problems.append(f"{frame.item.get_name()}: the model sees {len(features)} frames")
            continue
        feats = features[0]
        seen = TreePair(sampled_tree(registers_at, result.cycle, timing.selection_lags, "selection"),
                        sampled_tree(registers_at, result.cycle, timing.confidence_lags, "confidence"))
        conf_min = registers_at(result.cycle - timing.conf_min_lag).conf_min
        # A TEXTURE = 0 build's slots 5 and 6 read 0, as predict's do without `texture`.
        conf = predict(seen, feats.vector(), conf_min, texture=feats.texture() if texture_build() else None)
        label = int(conf.label[0])
        expected = Result(result.cycle, label, int(conf.confidence[0]), bool(conf.low_conf[0]), feats.proto_error or feats.overflow)
        if result != expected:
            out.problems.append(f"{frame.item}: RTL {result} != model {expected}")
        latency = result.cycle - frame.last
        if latency > latency_limit():
            out.problems.append(f"{frame.item.get_name()}: latency {latency} > {latency_limit()}")
        out.matched.append(Matched(frame, result, expected, int(conf.sel_leaf[0]), int(conf.conf_leaf[0]), frame.item.kind,
                                   conf_min))
    out.problems += [f"result with no frame: {r}" for r in pending]
    out.events.update(register_events(frames, accesses, out.matched))
    return out


def register_events(frames: list[SentFrame], accesses: list[Access], matched: list[Matched]) -> Counter:
    """Where each tree or CONF_MIN write landed: inside a frame, inside a pass window, or between frames."""
    events: Counter = Counter()
    earliest = max(bench_timing().selection_lags)
    windows = [(m.result.cycle - earliest - 3, m.result.cycle) for m in matched]
    for access in accesses:
        if regmap.SEL_NODE <= access.address < regmap.CONF_LEAF + 4 * 32:
            target = "tree write"
        elif access.address == regmap.CONF_MIN:
            target = "CONF_MIN write"
        else:
            continue
        if any(lo <= access.cycle <= hi for lo, hi in windows):
            events[target, "in a pass window"] += 1
        elif any(f.first <= access.cycle <= f.last for f in frames):
            events[target, "mid-frame"] += 1
        else:
            events[target, "between frames"] += 1
    return events


# Functional coverage of the top: every bin declared, so a bin no test reaches shows as 0.
COVER_BINS = {
    "frame size": ("1 beat", f"2 to {FINALISER_BEATS - 1} beats", f">= {FINALISER_BEATS} beats"),
    "frame kind": ("clean", *PROTOCOL_ERRORS),
    "source gaps": ("none", "random"),
    "sink back-pressure": ("never", "stalled"),
    "label": ("0 (CNN)", "1 (SGM)"),
    "low_conf": ("0", "1", "confidence == CONF_MIN"),
    "resets": ("rst at start", "soft reset mid-frame", "soft reset, result pending"),
    "tree write": ("between frames", "mid-frame", "in a pass window"),
    "CONF_MIN write": ("between frames", "mid-frame", "in a pass window"),
}


class Coverage(uvm_subscriber):
    def build_phase(self) -> None:
        self.sel_leaves: Counter = Counter()
        self.conf_leaves: Counter = Counter()
        self.labels: Counter = Counter()
        self.kinds: Counter = Counter()
        self.bins: dict[str, Counter] = {point: Counter() for point in COVER_BINS}
        self.bins["resets"]["rst at start"] += 1  # every test begins with one (TopEnv.reset)

    def write(self, matched: Matched) -> None:
        self.sel_leaves[matched.sel_leaf] += 1
        self.conf_leaves[matched.conf_leaf] += 1
        self.labels[matched.result.label] += 1
        self.kinds[matched.error_kind] += 1
        beats = len(matched.frame.item.stream)
        size = COVER_BINS["frame size"]
        self.bins["frame size"][size[0] if beats == 1 else size[1] if beats < FINALISER_BEATS else size[2]] += 1
        self.bins["frame kind"][matched.error_kind] += 1
        self.bins["source gaps"]["random" if matched.frame.gaps else "none"] += 1
        self.bins["sink back-pressure"]["stalled" if matched.frame.stalls else "never"] += 1
        self.bins["label"][COVER_BINS["label"][matched.result.label]] += 1
        self.bins["low_conf"][str(int(matched.result.low_conf))] += 1
        if matched.result.confidence == matched.conf_min:
            self.bins["low_conf"]["confidence == CONF_MIN"] += 1

    def add_events(self, events: Counter) -> None:
        for (point, name), count in events.items():
            self.bins[point][name] += count

    def report(self) -> dict[str, dict[str, int]]:
        return {point: {name: int(self.bins[point][name]) for name in names} for point, names in COVER_BINS.items()}

    def report_phase(self) -> None:
        self.logger.info(f"coverage: {len(self.sel_leaves)} selection leaves, {len(self.conf_leaves)} confidence leaves, "
                         f"labels {dict(self.labels)}, kinds {dict(self.kinds)}, bins {self.report()}")


class Scoreboard(uvm_component):
    def build_phase(self) -> None:
        self.frame_fifo = uvm_tlm_analysis_fifo("frame_fifo", self)
        self.access_fifo = uvm_tlm_analysis_fifo("access_fifo", self)
        self.result_fifo = uvm_tlm_analysis_fifo("result_fifo", self)
        self.cov_ap = uvm_analysis_port("cov_ap", self)
        self.outcome = Replay()

    @staticmethod
    def drain(fifo: uvm_tlm_analysis_fifo) -> list:
        items = []
        while fifo.can_get():
            _, item = fifo.try_get()
            items.append(item)
        return items

    def check_phase(self) -> None:
        frames, accesses, results = self.drain(self.frame_fifo), self.drain(self.access_fifo), self.drain(self.result_fifo)
        self.outcome = replay(frames, accesses, results, RegisterModel.at_reset(read_tree_files(INIT_DIR)))
        for matched in self.outcome.matched:
            self.cov_ap.write(matched)
        self.parent.coverage.add_events(self.outcome.events)
        self.logger.info(f"scoreboard: {len(frames)} frames, {len(results)} results, {len(self.outcome.matched)} matched, "
                         f"{len(self.outcome.dropped)} dropped by soft reset, {len(accesses)} register writes")
        assert not self.outcome.problems, "\n".join(self.outcome.problems[:10])


class TopEnv(uvm_env):
    def build_phase(self) -> None:
        self.reset_done = Event()
        self.frame_seqr = uvm_sequencer("frame_seqr", self)
        self.apb_seqr = uvm_sequencer("apb_seqr", self)
        self.axis_driver = AxisDriver("axis_driver", self)
        self.apb_driver = ApbDriver("apb_driver", self)
        self.monitor = ResultAgentMonitor("monitor", self)
        self.scoreboard = Scoreboard("scoreboard", self)
        self.coverage = Coverage("coverage", self)

    def connect_phase(self) -> None:
        self.axis_driver.seq_item_port.connect(self.frame_seqr.seq_item_export)
        self.apb_driver.seq_item_port.connect(self.apb_seqr.seq_item_export)
        self.axis_driver.ap.connect(self.scoreboard.frame_fifo.analysis_export)
        self.apb_driver.ap.connect(self.scoreboard.access_fifo.analysis_export)
        self.monitor.ap.connect(self.scoreboard.result_fifo.analysis_export)
        self.scoreboard.cov_ap.connect(self.coverage.analysis_export)

    async def reset(self) -> None:
        await start_clock_and_reset(cocotb.top)
        self.reset_done.set()

    async def quiet(self, clocks: int = 2 * TEXTURE_LATENCY_LIMIT) -> None:
        """Let every frame in flight come out."""
        for _ in range(clocks):
            await FallingEdge(cocotb.top.clk)
