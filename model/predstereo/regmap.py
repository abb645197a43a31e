"""Register map of SPEC section 5, shared by benches, the CLI and docs."""

from __future__ import annotations

from typing import Final

ID: Final = 0x000
VERSION: Final = 0x004
CTRL: Final = 0x008
STATUS: Final = 0x00C
CONF_MIN: Final = 0x010
FRAME_COUNT: Final = 0x014
RESULT: Final = 0x018
PIXELS: Final = 0x01C
FEATURE0: Final = 0x020
SEL_NODE: Final = 0x100
SEL_LEAF: Final = 0x180
CONF_NODE: Final = 0x200
CONF_LEAF: Final = 0x280

ID_VALUE: Final = 0x50535452  # "PSTR"
VERSION_VALUE: Final = 0x00010000  # 0.1.0 as {major[31:24], minor[23:16], patch[15:0]}

CTRL_ENABLE: Final = 1 << 0
CTRL_IRQ_ENABLE: Final = 1 << 1
CTRL_SOFT_RESET: Final = 1 << 2

STATUS_READY: Final = 1 << 0
STATUS_BUSY: Final = 1 << 1
STATUS_PROTO: Final = 1 << 2
STATUS_OVERFLOW: Final = 1 << 3


def feature(index: int) -> int:
    return FEATURE0 + 4 * index


def decode_result(word: int) -> dict[str, int | bool]:
    return {
        "label": word & 1,
        "confidence": (word >> 8) & 0xFF,
        "low_conf": bool(word >> 16 & 1),
        "error": bool(word >> 17 & 1),
    }


def mapped_addresses() -> list[int]:
    regs = list(range(0x000, 0x030, 4))
    trees = [base + 4 * i for base, count in ((SEL_NODE, 31), (SEL_LEAF, 32), (CONF_NODE, 31), (CONF_LEAF, 32)) for i in range(count)]
    return regs + trees
