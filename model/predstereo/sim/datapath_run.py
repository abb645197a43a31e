"""cocotb bench behind `predstereo sim`: streams one stored beat file and writes what came out."""

from __future__ import annotations

import json
import os
from pathlib import Path

import cocotb
import numpy as np

from ..stream import Stream
from .datapath import DatapathTB

INPUT_ENV = "PREDSTEREO_SIM_INPUT"
OUTPUT_ENV = "PREDSTEREO_SIM_OUTPUT"


@cocotb.test(timeout_time=200, timeout_unit="ms")
async def stream_pair(dut: object) -> None:
    data = np.load(os.environ[INPUT_ENV])
    stream = Stream(data["beats"], data["last"].astype(bool))
    tb = DatapathTB(dut)
    await tb.start()
    await tb.send(stream)
    await tb.drain()
    report = {
        "results": [dict(o.features.as_dict(), cycle=o.cycle) for o in tb.monitor.observed],
        "first_beat": tb.source.handshakes[0],
        "last_beats": tb.last_beat_cycles,
        "stall_cycles": tb.source.stall_cycles,
    }
    Path(os.environ[OUTPUT_ENV]).write_text(json.dumps(report))
