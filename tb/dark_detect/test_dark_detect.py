# SPDX-License-Identifier: Apache-2.0
"""predstereo_dark_detect over every combination of the three upper nibbles, and dark pixels under random slot masks."""

from __future__ import annotations

import cocotb
import numpy as np
import pytest
from cocotb.triggers import Timer
from predstereo.constants import DARK_LEVEL, PIXELS_PER_LINE
from predstereo.runners.cocotb_runner import SIMULATORS
from predstereo.tb.common import pack
from predstereo.tb.stimulus import bench_rng
from predstereo.tb.support import run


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
        drive(dut, red[idx], green[idx], blue[idx], valid)
        await Timer(1, "ns")
        got = int(dut.dark.value)
        expected = sum(1 << i for i in range(PIXELS_PER_LINE) if dark_ref[idx[i]] and valid[i])
        assert got == expected, f"combinations {idx[0]}..: {got:021b} != {expected:021b}"


def drive(dut: object, red: np.ndarray, green: np.ndarray, blue: np.ndarray, valid: np.ndarray) -> None:
    dut.red_upper.value = pack(red, 4)
    dut.green_upper.value = pack(green, 4)
    dut.blue_upper.value = pack(blue, 4)
    dut.slot_valid.value = pack(valid, 1)


@cocotb.test(timeout_time=50, timeout_unit="ms")
async def dark_pixels_under_random_masks(dut: object) -> None:
    """Half the slots dark, any slot invalid: a dark pixel in an invalid slot must not count."""
    rng, _ = bench_rng(32)
    lines, dark_in_invalid = 2000, 0
    for _ in range(lines):
        dark = rng.integers(0, 2, PIXELS_PER_LINE).astype(bool)
        # A bright pixel has at least one nonzero upper nibble, in one channel or several.
        nibbles = rng.integers(0, 16, (3, PIXELS_PER_LINE))
        nibbles[rng.integers(0, 3, PIXELS_PER_LINE), np.arange(PIXELS_PER_LINE)] |= rng.integers(1, 16, PIXELS_PER_LINE)
        nibbles[:, dark] = 0
        valid = rng.random(PIXELS_PER_LINE) < rng.random()
        drive(dut, nibbles[0], nibbles[1], nibbles[2], valid)
        await Timer(1, "ns")
        dark_in_invalid += int((dark & ~valid).sum())
        expected = pack(dark & valid, 1)
        got = int(dut.dark.value)
        assert got == expected, f"dark {pack(dark, 1):021b} valid {pack(valid, 1):021b}: {got:021b} != {expected:021b}"
    assert dark_in_invalid > lines, "the stimulus must put dark pixels in invalid slots"


@pytest.mark.parametrize("sim", SIMULATORS)
def test_dark_detect(sim: str) -> None:
    run("predstereo_dark_detect", __file__, sim)
