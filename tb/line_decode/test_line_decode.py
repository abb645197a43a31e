"""predstereo_line_decode: every pair of status bytes' counts and EOF bits, with and without tlast,
one status a clock, each checked the clock after."""

from __future__ import annotations

import cocotb
import numpy as np
import pytest
from cocotb.triggers import FallingEdge
from predstereo.constants import BEAT_BYTES, LINE_BYTES, STATUS_BYTE
from predstereo.features import line_checks
from predstereo.sim.bench import start_clock_and_reset
from predstereo.sim.runner import SIMULATORS
from predstereo.stream import Stream
from tb_support import run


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
        dut.last.value = int(last[i])
        await FallingEdge(dut.clk)
        assert int(dut.pixel_count.value) == pixels[i], f"status {beats[i, STATUS_BYTE]:#x}/{beats[i, 127]:#x}"
        assert int(dut.proto_error.value) == int(proto[i])
        # The mask matters only for a line that carries pixels (pixel_count > 0).
        if pixels[i]:
            assert int(dut.slot_valid_l.value) == int(dut.slot_valid_r.value) == (1 << int(pixels[i])) - 1


@pytest.mark.parametrize("sim", SIMULATORS)
def test_line_decode(sim: str) -> None:
    run("predstereo_line_decode", __file__, sim)
