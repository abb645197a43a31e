# SPDX-License-Identifier: Apache-2.0
"""predstereo_finaliser: frame sums in, the four features out (six with TEXTURE = 1), against the
golden model's integer formulas (predstereo.features, predstereo.texture), for random and extreme
sums, N = 0, N = 2^24 - 1 and, with the texture, Q = 0 and the largest steps.

Every run must take the same number of clocks whatever the data (the latency bound rests on
that), and a `start` while busy must be ignored.
"""

from __future__ import annotations

import cocotb
import numpy as np
import pytest
from cocotb.triggers import FallingEdge
from predstereo.features import features_from_sums
from predstereo.runners.cocotb_runner import SIMULATORS
from predstereo.tb.common import bench_params, pack_totals, start_clock_and_reset
from predstereo.tb.stimulus import bench_rng
from predstereo.tb.support import bench_parameters, run
from predstereo.texture import texture_from_sums

PIXEL_WIDTH = 24
TOP_N = (1 << PIXEL_WIDTH) - 1
RUN_LIMIT = 400  # clocks a run may take before the bench calls it a hang


def frames(rng: np.random.Generator, count: int) -> list[tuple[int, np.ndarray, np.ndarray, int, np.ndarray]]:
    """(N, sums (2, 3), dark (2,), Q, steps (2,)) with S <= 255 N, D <= N, Q < N and E <= 255 Q, as the
    accumulators give them."""
    out = []
    for n in [0, 1, 2, 21, TOP_N, TOP_N - 1] + [int(v) for v in rng.integers(1, TOP_N + 1, count)]:
        sums = rng.integers(0, 255 * n + 1, (2, 3)) if n else np.zeros((2, 3), np.int64)
        dark = rng.integers(0, n + 1, 2) if n else np.zeros(2, np.int64)
        if n and rng.random() < 0.3:
            sums[:] = 255 * n  # white: the largest means
        # Q is N less the lines counted (at least one line, at most N of them); 0 in frames of one-pixel lines.
        q = 0 if n < 2 or rng.random() < 0.15 else n - int(rng.integers(-(-n // 21), n + 1))
        steps = rng.integers(0, 255 * q + 1, 2) if q else np.zeros(2, np.int64)
        if q and rng.random() < 0.2:
            steps[:] = 255 * q  # every step 255: the largest T
        out.append((n, sums, dark, q, steps))
    return out


@cocotb.test(timeout_time=200, timeout_unit="ms")
async def features_match(dut: object) -> None:
    rng, seed = bench_rng(61)
    dut._log.info("seed %d", seed)
    dut.start.value = 0
    await start_clock_and_reset(dut)
    texture = bool(bench_params().get("TEXTURE", 0))
    run_clocks = set()
    for n, sums, dark, q, steps in frames(rng, 60):
        dut.totals.value = pack_totals({"pixels": n, "l_dark": dark[0], "r_dark": dark[1],
                                        **{f"{side}_{colour}": sums[i, c] for i, side in enumerate("lr")
                                           for c, colour in enumerate(("red", "green", "blue"))},
                                        "l_steps": steps[0], "r_steps": steps[1], "pairs": q}, PIXEL_WIDTH, texture)
        dut.start.value = 1
        await FallingEdge(dut.clk)
        clocks = 1
        dut.start.value = int(rng.random() < 0.5)  # a start while busy must change nothing
        while not int(dut.done.value):
            assert int(dut.busy.value) == 1, f"busy low {clocks} clocks into a run, before done"
            await FallingEdge(dut.clk)
            dut.start.value = int(rng.random() < 0.2)
            clocks += 1
            assert clocks < RUN_LIMIT, "no done"
        dut.start.value = 0
        run_clocks.add(clocks)
        b, k = features_from_sums(np.array([n]), sums[None], dark[None])
        got = [int(dut.brightness_l.value), int(dut.dark_share_l.value), int(dut.brightness_r.value), int(dut.dark_share_r.value)]
        want = [int(b[0, 0]), int(k[0, 0]), int(b[0, 1]), int(k[0, 1])]
        assert got == want, f"N={n}, sums={sums.tolist()}, dark={dark.tolist()}: RTL {got}, model {want}"
        got_t = [int(dut.texture_l.value), int(dut.texture_r.value)]
        want_t = [int(t) for t in texture_from_sums(steps, q)] if texture else [0, 0]
        assert got_t == want_t, f"Q={q}, E={steps.tolist()}: RTL T {got_t}, model {want_t}"
        await FallingEdge(dut.clk)
        assert int(dut.busy.value) == 0 and int(dut.done.value) == 0, "busy or done after a run"
        for _ in range(int(rng.integers(0, 3))):
            await FallingEdge(dut.clk)
    assert len(run_clocks) == 1, f"runs took {sorted(run_clocks)} clocks: the run length must not depend on the data"
    dut._log.info("every run: %d clocks from start to done", run_clocks.pop())


@pytest.mark.parametrize("sim", SIMULATORS)
@pytest.mark.parametrize("squarer", ["SERIAL", "LUT"])
def test_finaliser(sim: str, squarer: str) -> None:
    run("predstereo_finaliser", __file__, sim, bench_parameters(SQUARER=squarer))


@pytest.mark.parametrize(("sim", "squarer"), [
    ("verilator", "SERIAL"), ("verilator", "LUT"), ("verilator", "MUL"), ("icarus", "SERIAL"),
    pytest.param("icarus", "LUT", marks=pytest.mark.slow), pytest.param("icarus", "MUL", marks=pytest.mark.slow),
])
def test_finaliser_texture(sim: str, squarer: str) -> None:
    run("predstereo_finaliser", __file__, sim, bench_parameters(SQUARER=squarer, TEXTURE=1))
