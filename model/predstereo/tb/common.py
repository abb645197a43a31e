# SPDX-License-Identifier: Apache-2.0
"""Pieces every cocotb bench of the project uses: clock, reset, cycle count, parameters.

Benches drive inputs and sample outputs on the falling clock edge, half a
period away from the rising edge that registers them. That is race-free on
every simulator, whether or not it has evaluated the rising edge when
cocotb wakes up (Verilator has, Icarus has not).
"""

from __future__ import annotations

import json
import os
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from cocotb.clock import Clock
from cocotb.handle import SimHandleBase
from cocotb.simtime import get_sim_time
from cocotb.triggers import FallingEdge

from ..runners.cocotb_runner import CLOCK_PERIOD_NS

PARAMS_ENV = "PREDSTEREO_PARAMS"
# Set to a file, a bench appends one JSON line per test to it (frames, clocks, coverage bins).
SUMMARY_ENV = "PREDSTEREO_SUMMARY"


def append_summary(entry: dict[str, Any]) -> None:
    path = os.environ.get(SUMMARY_ENV, "")
    if path:
        with open(path, "a") as summary:
            summary.write(json.dumps(entry) + "\n")


def bench_params() -> dict[str, Any]:
    """The module parameters the pytest side passed, as a dict."""
    return json.loads(os.environ.get(PARAMS_ENV, "{}"))


def cycle() -> int:
    """Clock cycles since time 0 (rising edges seen so far)."""
    return int(get_sim_time("ns")) // CLOCK_PERIOD_NS


async def start_clock_and_reset(dut: SimHandleBase, reset_cycles: int = 3) -> None:
    Clock(dut.clk, CLOCK_PERIOD_NS, unit="ns").start()
    if hasattr(dut, "rst"):
        dut.rst.value = 1
        for _ in range(reset_cycles):
            await FallingEdge(dut.clk)
        dut.rst.value = 0
    await FallingEdge(dut.clk)


async def clock_checking_done(dut: SimHandleBase, until: int, expected: dict[int, int], output: str,
                              idle: dict[str, int]) -> None:
    """Clock on to cycle `until`, checking in every clock on the way that `done` is high exactly in the
    clocks `expected` names and that `output` then holds the value it gives; after each falling edge the
    inputs in `idle` go back to rest (a start or load counts in its own clock only)."""
    while True:
        now = cycle()
        assert int(dut.done.value) == (now in expected), f"done wrong in clock {now}"
        if now in expected:
            got = int(getattr(dut, output).value)
            assert got == expected[now], f"{output} {got} != {expected[now]} in clock {now}"
        if now >= until:
            return
        await FallingEdge(dut.clk)
        for name, value in idle.items():
            getattr(dut, name).value = value


def pack(values: Sequence[int] | np.ndarray, width: int) -> int:
    """Values as one bus word, element i in bits [width*i +: width]: how every vector port of the RTL is laid out."""
    return sum(int(v) << (width * i) for i, v in enumerate(np.asarray(values).tolist()))


# The frame totals' bus (predstereo_frame_acc's snap_totals, predstereo_finaliser's totals), low to high.
# A TEXTURE = 1 build goes on with each image's step sum E and the pair count Q (SPEC section 8).
TOTALS_FIELDS = ("pixels", "l_red", "l_green", "l_blue", "l_dark", "r_red", "r_green", "r_blue", "r_dark")
TEXTURE_FIELDS = ("l_steps", "r_steps", "pairs")


def totals_fields(texture: bool = False) -> tuple[str, ...]:
    return TOTALS_FIELDS + TEXTURE_FIELDS if texture else TOTALS_FIELDS


def totals_widths(pixel_width: int, texture: bool = False) -> tuple[int, ...]:
    """Each field's width, in totals_fields order: N, the dark counts and Q PIXEL_WIDTH bits, a sum 8 more."""
    return tuple(pixel_width if f in ("pixels", "pairs") or f.endswith("_dark") else pixel_width + 8
                 for f in totals_fields(texture))


def pack_totals(fields: Mapping[str, int], pixel_width: int, texture: bool = False) -> int:
    """The totals bus word of these fields (every one of totals_fields(texture))."""
    word, lsb = 0, 0
    for name, width in zip(totals_fields(texture), totals_widths(pixel_width, texture), strict=True):
        word |= int(fields[name]) << lsb
        lsb += width
    return word


def unpack_totals(word: int, pixel_width: int, texture: bool = False) -> dict[str, int]:
    """The fields of a totals bus word, by totals_fields(texture) name."""
    fields, lsb = {}, 0
    for name, width in zip(totals_fields(texture), totals_widths(pixel_width, texture), strict=True):
        fields[name] = (word >> lsb) & ((1 << width) - 1)
        lsb += width
    return fields
