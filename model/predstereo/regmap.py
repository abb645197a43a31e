# SPDX-License-Identifier: Apache-2.0
"""Register map of SPEC sections 5, 7 and 8: the one source of the addresses.

REGISTERS lists section 5's in SPEC order; SRAM_REGISTERS lists what
predstereo_sram_top adds (section 7's table, in its order: three new registers,
then the new bits of CTRL and STATUS); TEXTURE_REGISTERS those of a TEXTURE = 1
build (section 8). The benches, the CLI and the docs read the
constants below; rtl/predstereo_regs.v's address decode and docs/REGISTERS.md's
table are generated from REGISTERS (`python -m predstereo.regmap_gen`), and a
test fails when either differs from what it would generate; likewise
rtl/predstereo_sram_regs.v and the second docs table from SRAM_REGISTERS.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Final


@dataclass(frozen=True)
class Register:
    name: str
    address: int
    access: str
    content: str
    count: int = 1  # words of an array (FEATURE0..3, tree slots)


REGISTERS: Final = (
    Register("ID", 0x000, "RO", '0x50535452 ("PSTR")'),
    Register("VERSION", 0x004, "RO", "implementation version"),
    Register("CTRL", 0x008, "RW", "bit0 enable (reset 1), bit1 irq_enable, bit2 soft reset (self-clearing)"),
    Register("STATUS", 0x00C, "RO / W1C", "bit0 result ready, bit1 busy, bit2 protocol error, bit3 overflow"),
    Register("CONF_MIN", 0x010, "RW", "bits 7:0"),
    Register("FRAME_COUNT", 0x014, "RO", "frames completed since reset"),
    Register("RESULT", 0x018, "RO", "bit0 label, bits 15:8 confidence, bit16 low_conf, bit17 error"),
    Register("PIXELS", 0x01C, "RO", "N of the last frame"),
    Register("FEATURE", 0x020, "RO", "last frame's B_L, K_L, B_R, K_R", 4),
    Register("SEL_NODE", 0x100, "RW", "i = 0..30", 31),
    Register("SEL_LEAF", 0x180, "RW", "j = 0..31", 32),
    Register("CONF_NODE", 0x200, "RW", "", 31),
    Register("CONF_LEAF", 0x280, "RW", "", 32),
)
# predstereo_sram_top's additions (SPEC section 7).
SRAM_REGISTERS: Final = (
    Register("SRAM_LEFT_BASE", 0x030, "RW", "left_base: the frame's first left line (bits ADDR_WIDTH−1:0)"),
    Register("SRAM_RIGHT_BASE", 0x034, "RW", "right_base: the frame's first right line"),
    Register("SRAM_LINES", 0x038, "RW", "lines: the frame's length in lines"),
    Register("CTRL", 0x008, "RW", "bit3 start (self-clearing), as well as a `frame_start` input pin"),
    Register("STATUS", 0x00C, "RO / W1C", "bit4 reader busy (RO), bit5 start ignored while busy (W1C)"),
)
# A TEXTURE = 1 build's additions (SPEC section 8); a TEXTURE = 0 build leaves them unmapped.
TEXTURE_REGISTERS: Final = (
    Register("FEATURE5", 0x040, "RO", "last frame's T_L (8.12 fixed point)"),
    Register("FEATURE6", 0x044, "RO", "last frame's T_R"),
    Register("CAPS", 0x048, "RO", "bit0 TEXTURE (1); unmapped in a TEXTURE = 0 build, which answers PSLVERR and reads 0"),
)
_ADDRESS = {r.name: r.address for r in REGISTERS + SRAM_REGISTERS + TEXTURE_REGISTERS}

ID: Final = _ADDRESS["ID"]
VERSION: Final = _ADDRESS["VERSION"]
CTRL: Final = _ADDRESS["CTRL"]
STATUS: Final = _ADDRESS["STATUS"]
CONF_MIN: Final = _ADDRESS["CONF_MIN"]
FRAME_COUNT: Final = _ADDRESS["FRAME_COUNT"]
RESULT: Final = _ADDRESS["RESULT"]
PIXELS: Final = _ADDRESS["PIXELS"]
FEATURE0: Final = _ADDRESS["FEATURE"]
SEL_NODE: Final = _ADDRESS["SEL_NODE"]
SEL_LEAF: Final = _ADDRESS["SEL_LEAF"]
CONF_NODE: Final = _ADDRESS["CONF_NODE"]
CONF_LEAF: Final = _ADDRESS["CONF_LEAF"]
SRAM_LEFT_BASE: Final = _ADDRESS["SRAM_LEFT_BASE"]
SRAM_RIGHT_BASE: Final = _ADDRESS["SRAM_RIGHT_BASE"]
SRAM_LINES: Final = _ADDRESS["SRAM_LINES"]
FEATURE5: Final = _ADDRESS["FEATURE5"]
FEATURE6: Final = _ADDRESS["FEATURE6"]
CAPS: Final = _ADDRESS["CAPS"]
CAPS_TEXTURE: Final = 1 << 0

ID_VALUE: Final = 0x50535452  # "PSTR"
VERSION_VALUE: Final = 0x00010000  # 0.1.0 as {major[31:24], minor[23:16], patch[15:0]}

CTRL_ENABLE: Final = 1 << 0
CTRL_IRQ_ENABLE: Final = 1 << 1
CTRL_SOFT_RESET: Final = 1 << 2
CTRL_START: Final = 1 << 3  # predstereo_sram_top only

STATUS_READY: Final = 1 << 0
STATUS_BUSY: Final = 1 << 1
STATUS_PROTO: Final = 1 << 2
STATUS_OVERFLOW: Final = 1 << 3
STATUS_READER_BUSY: Final = 1 << 4  # predstereo_sram_top only
STATUS_START_IGNORED: Final = 1 << 5  # predstereo_sram_top only


def feature(index: int) -> int:
    return FEATURE0 + 4 * index


def decode_result(word: int) -> dict[str, int | bool]:
    return {
        "label": word & 1,
        "confidence": (word >> 8) & 0xFF,
        "low_conf": bool(word >> 16 & 1),
        "error": bool(word >> 17 & 1),
    }


def mapped_addresses(sram: bool = False, texture: bool = False) -> list[int]:
    """Every mapped word address of predstereo_top, or of predstereo_sram_top with `sram`, in a TEXTURE = 1 build
    with `texture`."""
    extra = [r.address for r in SRAM_REGISTERS if r.address not in _SECTION5] if sram else []
    extra += [r.address for r in TEXTURE_REGISTERS] if texture else []
    return sorted([r.address + 4 * i for r in REGISTERS for i in range(r.count)] + extra)


_SECTION5 = {r.address for r in REGISTERS}
