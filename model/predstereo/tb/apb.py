# SPDX-License-Identifier: Apache-2.0
"""An APB3 master for cocotb benches: one transfer at a time, setup then access phase."""

from __future__ import annotations

from cocotb.handle import SimHandleBase
from cocotb.triggers import FallingEdge, Timer

from .common import cycle


class ApbError(Exception):
    """The slave answered with pslverr."""


class ApbMaster:
    def __init__(self, dut: SimHandleBase) -> None:
        self.dut = dut
        self.clk = dut.clk
        for name in ("psel", "penable", "pwrite", "paddr", "pwdata"):
            getattr(dut, name).value = 0
        self.transfers = 0
        # (clock of the completing edge, address, data or None for a read, prdata, pslverr)
        self.log: list[tuple[int, int, int | None, int, bool]] = []

    async def transfer(self, address: int, data: int | None) -> tuple[int, bool]:
        """One read (data None) or write; returns (prdata, pslverr). Call just after a falling edge."""
        dut = self.dut
        dut.psel.value = 1
        dut.penable.value = 0
        dut.pwrite.value = int(data is not None)
        dut.paddr.value = address
        dut.pwdata.value = data or 0
        await FallingEdge(self.clk)
        dut.penable.value = 1
        # pready is always high: the access completes at the next rising edge;
        # sample the slave's answer while the access phase is on the bus.
        await Timer(1, "ns")
        rdata, error = int(dut.prdata.value), bool(int(dut.pslverr.value))
        await FallingEdge(self.clk)
        self.log.append((cycle(), address, data, rdata, error))
        dut.psel.value = 0
        dut.penable.value = 0
        dut.pwrite.value = 0
        self.transfers += 1
        return rdata, error

    async def write(self, address: int, data: int, expect_error: bool = False) -> None:
        _, error = await self.transfer(address, data)
        if error != expect_error:
            raise ApbError(f"write {address:#05x}: pslverr {error}, expected {expect_error}")

    async def read(self, address: int, expect_error: bool = False) -> int:
        data, error = await self.transfer(address, None)
        if error != expect_error:
            raise ApbError(f"read {address:#05x}: pslverr {error}, expected {expect_error}")
        return data
