"""predstereo_dark_detect over every combination of the three upper nibbles."""

from __future__ import annotations

import cocotb
import numpy as np
import pytest
from cocotb.triggers import Timer
from predstereo.constants import DARK_LEVEL, PIXELS_PER_LINE
from predstereo.sim.runner import SIMULATORS
from predstereo.sim.stimulus import bench_rng
from tb_support import run


def pack_nibbles(values: np.ndarray) -> int:
    return sum(int(v) << (4 * i) for i, v in enumerate(values.tolist()))


@cocotb.test(timeout_time=50, timeout_unit="ms")
async def every_upper_nibble_combination(dut: object) -> None:
    rng, _ = bench_rng(31)
    combos = np.arange(1 << 12)
    red, green, blue = combos >> 8, (combos >> 4) & 0xF, combos & 0xF
    # Full bytes with random lower nibbles, to state the rule on the bytes themselves.
    bytes_rgb = [(c << 4) | rng.integers(0, 16, c.shape) for c in (red, green, blue)]
    dark_ref = (bytes_rgb[0] <= DARK_LEVEL) & (bytes_rgb[1] <= DARK_LEVEL) & (bytes_rgb[2] <= DARK_LEVEL)
    padded = -(-combos.size // PIXELS_PER_LINE) * PIXELS_PER_LINE
    for start in range(0, padded, PIXELS_PER_LINE):
        idx = np.arange(start, start + PIXELS_PER_LINE) % combos.size
        valid = rng.integers(0, 2, PIXELS_PER_LINE) if start % 2 else np.ones(PIXELS_PER_LINE, np.int64)
        dut.red_upper.value = pack_nibbles(red[idx])
        dut.green_upper.value = pack_nibbles(green[idx])
        dut.blue_upper.value = pack_nibbles(blue[idx])
        dut.slot_valid.value = int("".join(str(int(v)) for v in valid[::-1]), 2)
        await Timer(1, "ns")
        got = int(dut.dark.value)
        expected = sum(1 << i for i in range(PIXELS_PER_LINE) if dark_ref[idx[i]] and valid[i])
        assert got == expected, f"combinations {idx[0]}..: {got:021b} != {expected:021b}"


@pytest.mark.parametrize("sim", SIMULATORS)
def test_dark_detect(sim: str) -> None:
    run("predstereo_dark_detect", __file__, sim)
