# SPDX-License-Identifier: Apache-2.0
"""Regression of predstereo_datapath against the golden model, bit for bit."""

from __future__ import annotations

import cocotb
import numpy as np
import pytest
from predstereo.runners.cocotb_runner import SIMULATORS
from predstereo.stream import Stream, concat, pack_pair
from predstereo.tb.axis import random_idle
from predstereo.tb.common import bench_params
from predstereo.tb.datapath import DatapathTB
from predstereo.tb.stimulus import (
    PROTOCOL_ERRORS,
    bench_rng,
    random_pair,
    random_size,
    with_protocol_error,
)
from predstereo.tb.support import ICARUS_SLOW, bench_parameters, run

FULL_SIZE = (375, 1242)


def make_tb(dut: object) -> DatapathTB:
    return DatapathTB(dut, bench_params().get("PIXEL_WIDTH", 24), bool(bench_params().get("TEXTURE", 0)))


@cocotb.test(timeout_time=200, timeout_unit="ms")
async def random_small_frames(dut: object) -> None:
    """Random sizes and contents, random tvalid gaps, back to back."""
    rng, seed = bench_rng(11)
    dut._log.info("seed %d", seed)
    tb = make_tb(dut)
    await tb.start()
    for index in range(24):
        h, w = random_size(rng, 4000)
        kind = ("random", "mixed", "dark")[index % 3]
        await tb.send(random_pair(rng, h, w, kind), random_idle(rng, float(rng.choice([0.0, 0.1, 0.5]))))
    await tb.drain()
    tb.check()


@cocotb.test(timeout_time=200, timeout_unit="ms")
async def extreme_frames(dut: object) -> None:
    """All black, all white, all dark, one pixel, one line, lengths around 21."""
    rng, _ = bench_rng(12)
    tb = make_tb(dut)
    await tb.start()
    for h, w, kind in [
        (1, 1, "black"), (1, 1, "white"), (1, 1, "dark"), (1, 20, "random"), (1, 21, "white"),
        (1, 22, "random"), (3, 7, "mixed"), (17, 13, "black"), (17, 13, "white"), (40, 41, "dark"),
        (2, 21 * 9, "mixed"),
    ]:
        await tb.send(random_pair(rng, h, w, kind))
    await tb.drain()
    tb.check()


@cocotb.test(timeout_time=200, timeout_unit="ms")
async def protocol_errors(dut: object) -> None:
    """Each protocol error, each followed by a clean frame that must come out clean."""
    rng, _ = bench_rng(13)
    tb = make_tb(dut)
    await tb.start()
    for kind in PROTOCOL_ERRORS:
        for _ in range(2):
            h, w = random_size(rng, 600)
            await tb.send(with_protocol_error(random_pair(rng, h, w), kind, rng))
            await tb.send(random_pair(rng, *random_size(rng, 600)))
    # Every line rejected: N = 0 must give zero features, not a division by zero.
    broken = random_pair(rng, 2, 30)
    beats = broken.beats.copy()
    beats[:, 63] &= 0xE0
    beats[:, 127] &= 0xE0
    await tb.send(Stream(beats, broken.last))
    await tb.send(random_pair(rng, 5, 5))
    await tb.drain()
    tb.check()
    flagged = [o.features.proto_error for o in tb.monitor.observed]
    assert flagged == [True, False] * (2 * len(PROTOCOL_ERRORS)) + [True, False]


@cocotb.test(timeout_time=200, timeout_unit="ms")
async def tiny_frames_back_to_back(dut: object) -> None:
    """One-beat frames with no gaps: the finaliser is the bottleneck and tready must hold the stream."""
    rng, _ = bench_rng(14)
    tb = make_tb(dut)
    await tb.start()
    stream = concat([random_pair(rng, 1, int(rng.integers(1, 22))) for _ in range(6)])
    await tb.send(stream)
    await tb.drain()
    tb.check()
    assert tb.source.stall_cycles > 0, "one-beat frames back to back must be held off by tready"


@cocotb.test(timeout_time=200, timeout_unit="ms")
async def sustained_throughput(dut: object) -> None:
    """Frames longer than the finaliser stream at one beat per clock: no stall, no gap."""
    rng, _ = bench_rng(15)
    tb = make_tb(dut)
    await tb.start()
    stream = concat([random_pair(rng, 64, 96 + 3 * i) for i in range(4)])
    await tb.send(stream)
    await tb.drain()
    tb.check()
    handshakes = np.array(tb.source.handshakes)
    assert tb.source.stall_cycles == 0
    assert np.all(np.diff(handshakes) == 1), "one beat per clock while the source never idles"
    dut._log.info("beats %d in %d clocks; latencies %s", len(stream), handshakes[-1] - handshakes[0] + 1, tb.latencies())


@cocotb.test(timeout_time=2000, timeout_unit="ms")
async def full_size_frames(dut: object) -> None:
    """1242x375 frames (22,179 beats each) back to back, random content."""
    rng, _ = bench_rng(16)
    tb = make_tb(dut)
    await tb.start()
    for kind in bench_params().get("FULL_KINDS", ["mixed"]):
        await tb.send(random_pair(rng, *FULL_SIZE, kind))
    await tb.drain()
    tb.check()
    dut._log.info("full frame clocks %d, latency %s", len(tb.source.handshakes), tb.latencies())


@cocotb.test(timeout_time=1000, timeout_unit="ms")
async def overflow(dut: object) -> None:
    """More pixels than PIXEL_WIDTH counts: flagged, no hang, and the next frame is clean."""
    width = bench_params().get("PIXEL_WIDTH", 24)
    rng, _ = bench_rng(17)
    tb = make_tb(dut)
    await tb.start()
    limit = (1 << width) - 1
    for pixels in (limit, limit + 1, limit + 21 * 5 + 3):
        await tb.send(pack_pair(*(rng.integers(0, 256, (1, pixels, 3), dtype=np.uint8) for _ in range(2))))
        await tb.send(random_pair(rng, 3, 9))
    await tb.drain()
    tb.check()
    assert [o.features.overflow for o in tb.monitor.observed] == [False, False, True, False, True, False]


REGULAR = ["random_small_frames", "extreme_frames", "protocol_errors", "tiny_frames_back_to_back",
           "sustained_throughput"]


@pytest.mark.parametrize(("sim", "squarer"), [
    *[(sim, "SERIAL") for sim in SIMULATORS],
    *[pytest.param("icarus", squarer, marks=pytest.mark.slow) for squarer in ("LUT", "MUL")],
    *[("verilator", squarer) for squarer in ("LUT", "MUL")],
])
def test_datapath(sim: str, squarer: str) -> None:
    run("predstereo_datapath", __file__, sim, bench_parameters(SQUARER=squarer), testcase=REGULAR)


@pytest.mark.parametrize("sim", ICARUS_SLOW)
@pytest.mark.parametrize("tree_pipe", [0x00, 0x20, 0x3F])
def test_datapath_pipelines(sim: str, tree_pipe: int) -> None:
    """Other adder-tree pipeline settings change latency, never results."""
    params = bench_parameters(SQUARER="SERIAL", TREE_PIPE=tree_pipe)
    run("predstereo_datapath", __file__, sim, params, testcase=["random_small_frames", "sustained_throughput"])


@pytest.mark.parametrize("sim", ICARUS_SLOW)
def test_datapath_area_profile(sim: str) -> None:
    """The ASIC build: no beat or line registers, combinational line checks, accumulators that clear."""
    run("predstereo_datapath", __file__, sim, bench_parameters(SQUARER="SERIAL", PROFILE="AREA"), testcase=REGULAR)


@pytest.mark.parametrize("sim", ICARUS_SLOW)
def test_datapath_area_overflow(sim: str) -> None:
    """Overflow in the clearing accumulators, at 10 bits."""
    run("predstereo_datapath", __file__, sim, bench_parameters(SQUARER="SERIAL", PROFILE="AREA", PIXEL_WIDTH=10),
        testcase=["overflow"])


@pytest.mark.parametrize("sim", SIMULATORS)
def test_datapath_overflow(sim: str) -> None:
    """A 10-bit pixel counter makes overflow cheap to reach; the logic is the same at 24 bits."""
    run("predstereo_datapath", __file__, sim, bench_parameters(SQUARER="SERIAL", PIXEL_WIDTH=10), testcase=["overflow"])


@pytest.mark.parametrize("sim", SIMULATORS)
def test_datapath_full_size(sim: str) -> None:
    run("predstereo_datapath", __file__, sim, bench_parameters(SQUARER="LUT"), testcase=["full_size_frames"])


@pytest.mark.slow
@pytest.mark.parametrize("sim", SIMULATORS)
def test_datapath_full_size_sweep(sim: str) -> None:
    """Full-size frames of every kind."""
    params = bench_parameters(SQUARER="LUT", FULL_KINDS=["black", "white", "dark", "random", "mixed"])
    run("predstereo_datapath", __file__, sim, params, testcase=["full_size_frames"])


@pytest.mark.slow
def test_datapath_overflow_24_bits() -> None:
    """Overflow at SPEC's 24-bit width: six frames of about 800,000 beats each.
    Verilator only: Icarus needs about 1 ms a clock on this design, 80 minutes
    here; the same RTL overflows at 10 bits on both simulators in make test."""
    run("predstereo_datapath", __file__, "verilator", bench_parameters(SQUARER="SERIAL"), testcase=["overflow"])


@pytest.mark.parametrize(("sim", "profile"), [
    ("verilator", "SPEED"),
    ("verilator", "AREA"),
    pytest.param("icarus", "SPEED", marks=pytest.mark.slow),
    pytest.param("icarus", "AREA", marks=pytest.mark.slow),
])
def test_datapath_texture(sim: str, profile: str) -> None:
    """TEXTURE = 1 (SPEC section 8): T_L and T_R bit-exact beside the paper's features, within 640 clocks."""
    run("predstereo_datapath", __file__, sim, bench_parameters(SQUARER="SERIAL", PROFILE=profile, TEXTURE=1), testcase=REGULAR)


@pytest.mark.parametrize(("sim", "profile"), [("verilator", "SPEED"), ("verilator", "AREA")])
def test_datapath_texture_overflow(sim: str, profile: str) -> None:
    """The lines an overflow drops add no steps and no pairs."""
    run("predstereo_datapath", __file__, sim, bench_parameters(SQUARER="SERIAL", PROFILE=profile, PIXEL_WIDTH=10, TEXTURE=1),
        testcase=["overflow"])


@pytest.mark.parametrize("squarer", ["LUT", "MUL"])
def test_datapath_texture_squarers(squarer: str) -> None:
    """T's divisions end the run whatever the squarer's form."""
    run("predstereo_datapath", __file__, "verilator", bench_parameters(SQUARER=squarer, TEXTURE=1),
        testcase=["extreme_frames", "tiny_frames_back_to_back"])


@pytest.mark.slow
@pytest.mark.parametrize("sim", SIMULATORS)
def test_datapath_texture_full_size(sim: str) -> None:
    run("predstereo_datapath", __file__, sim, bench_parameters(SQUARER="LUT", TEXTURE=1), testcase=["full_size_frames"])
