"""Pieces every cocotb bench of the project uses: clock, reset, cycle count, parameters.

Benches drive inputs and sample outputs on the falling clock edge, half a
period away from the rising edge that registers them. That is race-free on
every simulator, whether or not it has evaluated the rising edge when
cocotb wakes up (Verilator has, Icarus has not).
"""

from __future__ import annotations

import json
import os
from typing import Any

from cocotb.clock import Clock
from cocotb.handle import SimHandleBase
from cocotb.simtime import get_sim_time
from cocotb.triggers import FallingEdge

from .runner import CLOCK_PERIOD_NS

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
