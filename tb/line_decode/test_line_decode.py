"""predstereo_line_decode: every pair of status bytes' counts and EOF bits, with and without tlast,
one status a clock, each checked the clock after; each copy of each slot mask from its own copy of
the count (the copies get different counts, so a crossed copy shows)."""

from __future__ import annotations

import cocotb
import numpy as np
import pytest
from cocotb.triggers import FallingEdge
from predstereo.constants import BEAT_BYTES, LINE_BYTES, PIXELS_PER_LINE, STATUS_BYTE
from predstereo.features import line_checks
from predstereo.sim.bench import start_clock_and_reset
from predstereo.sim.runner import SIMULATORS
from predstereo.stream import Stream
from tb_support import run

MASK_COPIES = 3


def mask_of(count: int) -> int:
    """Slots below the count: a line with a bad count carries no pixels, so its mask is free, but
    the RTL's is this one."""
    return (1 << min(count, PIXELS_PER_LINE)) - 1


@cocotb.test(timeout_time=100, timeout_unit="ms")
async def every_status_combination(dut: object) -> None:
    grid = np.array(np.meshgrid(np.arange(32), np.arange(32), [0, 1], [0, 1], [0, 1], [0, 3], indexing="ij"))
    count_l, count_r, eof_l, eof_r, last, reserved = (g.reshape(-1) for g in grid)
    beats = np.zeros((count_l.size, BEAT_BYTES), np.uint8)
    beats[:, STATUS_BYTE] = count_l | (eof_l << 7) | (reserved << 5)
    beats[:, LINE_BYTES + STATUS_BYTE] = count_r | (eof_r << 7)
    stream = Stream(beats, last.astype(bool))
    pixels, proto = line_checks(stream)
    await start_clock_and_reset(dut)
    for i in range(len(stream)):
        dut.status_l.value = int(beats[i, STATUS_BYTE])
        dut.status_r.value = int(beats[i, LINE_BYTES + STATUS_BYTE])
        # Copy c of the counts takes row i + 7c: a copy wired to the wrong mask gives a wrong mask.
        rows = [(i + 7 * c) % len(stream) for c in range(MASK_COPIES)]
        dut.mask_count_l.value = sum(int(count_l[r]) << (5 * c) for c, r in enumerate(rows))
        dut.mask_count_r.value = sum(int(count_r[r]) << (5 * c) for c, r in enumerate(rows))
        dut.last.value = int(last[i])
        await FallingEdge(dut.clk)
        assert int(dut.pixel_count.value) == pixels[i], f"status {beats[i, STATUS_BYTE]:#x}/{beats[i, 127]:#x}"
        assert int(dut.proto_error.value) == int(proto[i])
        want_l = sum(mask_of(int(count_l[r])) << (PIXELS_PER_LINE * c) for c, r in enumerate(rows))
        want_r = sum(mask_of(int(count_r[r])) << (PIXELS_PER_LINE * c) for c, r in enumerate(rows))
        assert int(dut.slot_valid_l.value) == want_l, f"left masks, row {i}"
        assert int(dut.slot_valid_r.value) == want_r, f"right masks, row {i}"


@pytest.mark.parametrize("sim", SIMULATORS)
def test_line_decode(sim: str) -> None:
    run("predstereo_line_decode", __file__, sim)
