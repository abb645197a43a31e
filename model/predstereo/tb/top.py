# SPDX-License-Identifier: Apache-2.0
"""Bench components for `predstereo_top` and `predstereo_sram_top`: result monitor, tree loading over APB, and a TB."""

from __future__ import annotations

from dataclasses import dataclass

import cocotb
from cocotb.handle import SimHandleBase
from cocotb.triggers import FallingEdge, RisingEdge

from .. import regmap
from ..treefiles import TreePair, node_words
from .apb import ApbMaster
from .axis import StreamSource
from .common import cycle, start_clock_and_reset
from .sram_front import SramFront


@dataclass(frozen=True)
class Result:
    cycle: int
    label: int
    confidence: int
    low_conf: bool
    error: bool


class ResultMonitor:
    def __init__(self, dut: SimHandleBase) -> None:
        self.dut = dut
        self.results: list[Result] = []
        self.listeners: list = []

    async def run(self) -> None:
        """Asleep until result_valid rises (not woken every clock), then one result per clock it stays high,
        so that results in consecutive clocks are all taken."""
        dut = self.dut
        while True:
            await RisingEdge(dut.result_valid)
            await FallingEdge(dut.clk)
            while int(dut.result_valid.value):
                self.take()
                await FallingEdge(dut.clk)

    def take(self) -> None:
        dut = self.dut
        result = Result(cycle(), int(dut.result_label.value), int(dut.result_conf.value),
                        bool(int(dut.result_low_conf.value)), bool(int(dut.result_error.value)))
        self.results.append(result)
        for listener in self.listeners:
            listener(result)


def tree_writes(pair: TreePair) -> list[tuple[int, int]]:
    """(address, word) of every tree register, selection bank then confidence bank."""
    writes = []
    for base_node, base_leaf, tree in ((regmap.SEL_NODE, regmap.SEL_LEAF, pair.selection),
                                       (regmap.CONF_NODE, regmap.CONF_LEAF, pair.confidence)):
        writes += [(base_node + 4 * i, w) for i, w in enumerate(node_words(tree))]
        writes += [(base_leaf + 4 * j, int(v)) for j, v in enumerate(tree.leaf_value)]
    return writes


class TopTB:
    """predstereo_top with a stream source, or (`sram` = (READ_LATENCY, ADDR_WIDTH)) predstereo_sram_top
    with frames sent through its SRAM; `source.send(stream)` and `source.handshakes` work for both."""

    def __init__(self, dut: SimHandleBase, sram: tuple[int, int] | None = None) -> None:
        self.dut = dut
        self.sram = sram
        self.source: StreamSource | SramFront | None = None if sram else StreamSource(dut)
        self.apb = ApbMaster(dut)
        self.monitor = ResultMonitor(dut)

    async def program(self, writes: list[tuple[int, int]]) -> None:
        for address, word in writes:
            await self.apb.write(address, word)

    async def start(self) -> None:
        await start_clock_and_reset(self.dut)
        cocotb.start_soon(self.monitor.run())
        if self.sram is not None:
            self.source = SramFront(self.dut, *self.sram, program=self.program)

    async def load_tree(self, pair: TreePair) -> None:
        for address, word in tree_writes(pair):
            await self.apb.write(address, word)

    async def wait_results(self, count: int, limit: int = 1100) -> None:
        for _ in range(limit):
            if len(self.monitor.results) >= count:
                return
            await FallingEdge(self.dut.clk)
