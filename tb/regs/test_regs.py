# SPDX-License-Identifier: Apache-2.0
"""predstereo_regs: reset values, read-back, W1C, soft reset, pslverr, irq."""

from __future__ import annotations

import cocotb
import numpy as np
import pytest
from cocotb.triggers import FallingEdge
from predstereo import regmap
from predstereo.constants import FEATURE_WIDTH
from predstereo.paths import INIT_DIR
from predstereo.runners.cocotb_runner import SIMULATORS
from predstereo.tb.apb import ApbMaster
from predstereo.tb.common import bench_params, pack, start_clock_and_reset
from predstereo.tb.stimulus import bench_rng
from predstereo.tb.support import run
from predstereo.tb.top import tree_writes
from predstereo.treefiles import read_tree_files

RESULT_INPUTS = ("result_valid", "result_label", "result_conf", "result_low_conf", "result_proto_error",
                 "result_overflow", "result_pixels", "result_features", "busy")


def texture() -> bool:
    """A TEXTURE = 1 build: six features on the result bus, FEATURE5, FEATURE6 and CAPS mapped."""
    return bool(int(bench_params().get("TEXTURE", 0)))


def tree_register_width(address: int) -> int:
    if regmap.SEL_LEAF <= address < regmap.CONF_NODE:
        return 1
    if address >= regmap.CONF_LEAF:
        return 8
    return 23


async def setup(dut: object) -> ApbMaster:
    for name in RESULT_INPUTS:
        getattr(dut, name).value = 0
    apb = ApbMaster(dut)
    await start_clock_and_reset(dut)
    return apb


async def pulse_result(dut: object, proto: bool = False, overflow: bool = False, label: int = 1, conf: int = 77,
                       low: bool = False, pixels: int = 1234, features: tuple = (1, 2, 3, 4)) -> None:
    dut.result_valid.value = 1
    dut.result_label.value = label
    dut.result_conf.value = conf
    dut.result_low_conf.value = int(low)
    dut.result_proto_error.value = int(proto)
    dut.result_overflow.value = int(overflow)
    dut.result_pixels.value = pixels
    dut.result_features.value = pack(features[: 6 if texture() else 4], FEATURE_WIDTH)
    await FallingEdge(dut.clk)
    dut.result_valid.value = 0


@cocotb.test(timeout_time=10, timeout_unit="ms")
async def reset_values(dut: object) -> None:
    apb = await setup(dut)
    expected = {regmap.ID: regmap.ID_VALUE, regmap.VERSION: regmap.VERSION_VALUE, regmap.CTRL: regmap.CTRL_ENABLE,
                regmap.STATUS: 0, regmap.CONF_MIN: 50, regmap.FRAME_COUNT: 0, regmap.RESULT: 0, regmap.PIXELS: 0}
    expected.update({regmap.feature(i): 0 for i in range(4)})
    expected.update(dict(tree_writes(read_tree_files(INIT_DIR))))
    for address, value in expected.items():
        got = await apb.read(address)
        assert got == value, f"{address:#05x} after reset: {got:#x}, expected {value:#x}"
    # With no CTRL write under way, enable_next is CTRL.enable itself.
    assert int(dut.irq.value) == 0 and int(dut.enable_next.value) == 1


@cocotb.test(timeout_time=20, timeout_unit="ms")
async def write_and_read_back(dut: object) -> None:
    rng, _ = bench_rng(61)
    apb = await setup(dut)
    await apb.write(regmap.CTRL, 0xFFFF_FFFB)   # all but soft reset
    assert await apb.read(regmap.CTRL) == 0b11
    await apb.write(regmap.CTRL, 0)
    assert await apb.read(regmap.CTRL) == 0 and int(dut.enable_next.value) == 0
    await apb.write(regmap.CONF_MIN, 0x1234)
    assert await apb.read(regmap.CONF_MIN) == 0x34 and int(dut.conf_min.value) == 0x34
    tree_addresses = [a for a in regmap.mapped_addresses() if a >= regmap.SEL_NODE]
    values = {a: int(rng.integers(0, 1 << 32)) for a in tree_addresses}
    for address, value in values.items():
        await apb.write(address, value)
    for address, value in values.items():
        assert await apb.read(address) == value & ((1 << tree_register_width(address)) - 1), f"{address:#05x}"
    # The flattened buses the tree sees hold the same words.
    sel_nodes = int(dut.sel_nodes.value)
    for i in range(31):
        assert (sel_nodes >> (23 * i)) & ((1 << 23) - 1) == values[regmap.SEL_NODE + 4 * i] & ((1 << 23) - 1)
    for address in (regmap.ID, regmap.VERSION, regmap.FRAME_COUNT, regmap.RESULT, regmap.PIXELS, regmap.feature(2)):
        before = await apb.read(address)
        await apb.write(address, 0xDEADBEEF)  # read-only: ignored, no error
        assert await apb.read(address) == before


@cocotb.test(timeout_time=10, timeout_unit="ms")
async def status_w1c_counters_and_irq(dut: object) -> None:
    apb = await setup(dut)
    await apb.write(regmap.CTRL, regmap.CTRL_ENABLE | regmap.CTRL_IRQ_ENABLE)
    await pulse_result(dut, proto=True, overflow=True, label=1, conf=33, low=True, pixels=999, features=(5, 6, 7, 8))
    assert await apb.read(regmap.STATUS) == regmap.STATUS_READY | regmap.STATUS_PROTO | regmap.STATUS_OVERFLOW
    assert int(dut.irq.value) == 1
    assert regmap.decode_result(await apb.read(regmap.RESULT)) == {"label": 1, "confidence": 33, "low_conf": True, "error": True}
    assert await apb.read(regmap.PIXELS) == 999
    assert [await apb.read(regmap.feature(i)) for i in range(4)] == [5, 6, 7, 8]
    await apb.write(regmap.STATUS, 0)  # writing zeros clears nothing
    assert await apb.read(regmap.STATUS) == 0b1101
    for bit in (regmap.STATUS_PROTO, regmap.STATUS_READY, regmap.STATUS_OVERFLOW):
        before = await apb.read(regmap.STATUS)
        await apb.write(regmap.STATUS, bit | regmap.STATUS_BUSY)
        assert await apb.read(regmap.STATUS) == before & ~bit
    assert int(dut.irq.value) == 0
    await pulse_result(dut)
    assert await apb.read(regmap.FRAME_COUNT) == 2
    assert regmap.decode_result(await apb.read(regmap.RESULT))["error"] is False
    dut.busy.value = 1
    assert await apb.read(regmap.STATUS) & regmap.STATUS_BUSY
    dut.busy.value = 0
    # A new result in the very clock of a clear: the new result wins.
    await apb.write(regmap.STATUS, regmap.STATUS_READY)
    dut.psel.value, dut.pwrite.value, dut.paddr.value, dut.pwdata.value = 1, 1, regmap.STATUS, regmap.STATUS_READY
    await FallingEdge(dut.clk)
    dut.penable.value = 1
    await pulse_result(dut)
    dut.psel.value, dut.penable.value = 0, 0
    assert await apb.read(regmap.STATUS) & regmap.STATUS_READY


@cocotb.test(timeout_time=10, timeout_unit="ms")
async def soft_reset_keeps_configuration(dut: object) -> None:
    apb = await setup(dut)
    await apb.write(regmap.CONF_MIN, 70)
    await apb.write(regmap.SEL_NODE + 8, 0x123456)
    await apb.write(regmap.CTRL, regmap.CTRL_ENABLE | regmap.CTRL_IRQ_ENABLE)
    await pulse_result(dut, proto=True)
    await pulse_result(dut)
    pulses = 0
    await apb.transfer(regmap.CTRL, regmap.CTRL_ENABLE | regmap.CTRL_IRQ_ENABLE | regmap.CTRL_SOFT_RESET)
    for _ in range(4):
        pulses += int(dut.soft_reset.value)
        await FallingEdge(dut.clk)
    assert pulses == 1, "soft reset is a one-clock pulse"
    assert await apb.read(regmap.CTRL) == 0b11, "soft reset clears itself and keeps enable and irq_enable"
    for address in (regmap.STATUS, regmap.FRAME_COUNT, regmap.RESULT, regmap.PIXELS, regmap.feature(0)):
        assert await apb.read(address) == 0, f"{address:#05x} survives a soft reset"
    assert await apb.read(regmap.CONF_MIN) == 70
    assert await apb.read(regmap.SEL_NODE + 8) == 0x123456


@cocotb.test(timeout_time=20, timeout_unit="ms")
async def unmapped_addresses_raise_pslverr(dut: object) -> None:
    apb = await setup(dut)
    mapped = set(regmap.mapped_addresses(texture=texture()))
    for address in range(0, 0x1000, 4):
        data, error = await apb.transfer(address, None)
        assert error == (address not in mapped), f"{address:#05x}: pslverr {error}"
        if error:
            assert data == 0
            _, write_error = await apb.transfer(address, 0xFFFFFFFF)
            assert write_error
    for address in (0x001, 0x102, 0x283, 0x00E):
        data, error = await apb.transfer(address, None)
        assert error and data == 0, f"unaligned {address:#05x}"
    assert await apb.read(regmap.CTRL) == regmap.CTRL_ENABLE, "an unmapped write changed a register"
    assert int(np.uint32(await apb.read(regmap.ID))) == regmap.ID_VALUE


@cocotb.test(timeout_time=10, timeout_unit="ms")
async def texture_registers(dut: object) -> None:
    """SPEC section 8: FEATURE5 and FEATURE6 load with each result and clear at a soft reset; CAPS reads
    TEXTURE. A TEXTURE = 0 build answers all three with pslverr and 0 (unmapped_addresses_raise_pslverr)."""
    if not texture():
        return
    apb = await setup(dut)
    assert await apb.read(regmap.CAPS) == regmap.CAPS_TEXTURE
    assert [await apb.read(a) for a in (regmap.FEATURE5, regmap.FEATURE6)] == [0, 0]
    top = (1 << FEATURE_WIDTH) - 1
    await pulse_result(dut, features=(1, 2, 3, 4, top, 12345))
    assert [await apb.read(a) for a in (regmap.FEATURE5, regmap.FEATURE6)] == [top, 12345]
    assert [await apb.read(regmap.feature(i)) for i in range(4)] == [1, 2, 3, 4]
    await apb.write(regmap.FEATURE5, 7)  # read-only: ignored
    assert await apb.read(regmap.FEATURE5) == top
    await apb.write(regmap.CTRL, regmap.CTRL_ENABLE | regmap.CTRL_SOFT_RESET)
    for _ in range(3):
        await FallingEdge(dut.clk)
    assert [await apb.read(a) for a in (regmap.FEATURE5, regmap.FEATURE6, regmap.CAPS)] == [0, 0, regmap.CAPS_TEXTURE]


@pytest.mark.parametrize("texture", [0, 1])
@pytest.mark.parametrize("sim", SIMULATORS)
def test_regs(sim: str, texture: int) -> None:
    params = {f"{n.upper()}_FILE": str(INIT_DIR / f"{n}.mem") for n in ("sel_nodes", "sel_leaves", "conf_nodes", "conf_leaves")}
    run("predstereo_regs", __file__, sim, {**params, "TEXTURE": texture})
