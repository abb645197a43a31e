# SPDX-License-Identifier: Apache-2.0
"""cocotb bench behind `predstereo sim`: loads a tree over APB, streams one
stored frame through predstereo_top (or, with FRONT_ENV set, reads it through
predstereo_sram_top's SRAM), and writes what came out."""

from __future__ import annotations

import json
import os
from pathlib import Path

import cocotb
import numpy as np

from .. import regmap
from ..predictor import needs_texture
from ..stream import Stream
from ..treefiles import read_tree_files
from .sram_front import SramFront
from .top import TopTB, tree_writes

INPUT_ENV = "PREDSTEREO_SIM_INPUT"
TREE_ENV = "PREDSTEREO_SIM_TREE"
OUTPUT_ENV = "PREDSTEREO_SIM_OUTPUT"
# "READ_LATENCY,ADDR_WIDTH" of predstereo_sram_top; unset for predstereo_top.
FRONT_ENV = "PREDSTEREO_SIM_SRAM"


@cocotb.test(timeout_time=400, timeout_unit="ms")
async def stream_pair(dut: object) -> None:
    data = np.load(os.environ[INPUT_ENV])
    stream = Stream(data["beats"], data["last"].astype(bool))
    sram = os.environ.get(FRONT_ENV, "")
    tb = TopTB(dut, tuple(int(v) for v in sram.split(",")) if sram else None)  # type: ignore[arg-type]
    await tb.start()
    tree = read_tree_files(Path(os.environ[TREE_ENV]))
    # A TEXTURE = 0 build leaves CAPS unmapped (pslverr, reads 0): bit 0 clear either way.
    caps, _ = await tb.apb.transfer(regmap.CAPS, None)
    texture = bool(caps & regmap.CAPS_TEXTURE)
    if needs_texture(tree) and not texture:
        Path(os.environ[OUTPUT_ENV]).write_text(json.dumps({"refused": "the tree tests T_L or T_R (slots 5, 6) and the "
                                                                      "build's CAPS bit 0 is 0 (TEXTURE = 0)"}))
        return
    await tb.load_tree(tree)
    await tb.source.send(stream)
    last_beat = tb.source.handshakes[-1]
    await tb.wait_results(1)
    registers = {
        "RESULT": await tb.apb.read(regmap.RESULT),
        "PIXELS": await tb.apb.read(regmap.PIXELS),
        "FEATURES": [await tb.apb.read(regmap.feature(i)) for i in range(4)],
        "TEXTURE": [await tb.apb.read(a) for a in (regmap.FEATURE5, regmap.FEATURE6)] if texture else None,
        "CAPS": caps,
        "STATUS": await tb.apb.read(regmap.STATUS),
        "FRAME_COUNT": await tb.apb.read(regmap.FRAME_COUNT),
    }
    report = {
        "results": [r.__dict__ for r in tb.monitor.results],
        "first_beat": tb.source.handshakes[0],
        "start": tb.source.starts[0] if isinstance(tb.source, SramFront) else None,
        "tree_writes": len(tree_writes(tree)),
        "last_beat": last_beat,
        "stall_cycles": tb.source.stall_cycles,
        "registers": registers,
        "apb_transfers": tb.apb.transfers,
    }
    Path(os.environ[OUTPUT_ENV]).write_text(json.dumps(report))
