# SPDX-License-Identifier: Apache-2.0
"""The 65536-entry 8x8-bit product table and the three-lookup squarer it serves.

Entry {a, b} (a the high address byte) holds a * b. A 16-bit A = {AH, AL}
squares as AL*AL + 2*(AH*AL)<<8 + (AH*AH)<<16: three lookups, shifts and adds.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

TABLE_ENTRIES = 1 << 16


def product_table() -> np.ndarray:
    a = np.arange(256, dtype=np.uint32)
    return (a[:, None] * a[None, :]).reshape(-1)


def write_product_mem(path: Path) -> None:
    """The table as `$readmemh` text: one 4-digit hex word a line, address order."""
    table = product_table()
    path.write_text("".join(f"{int(v):04x}\n" for v in table))


def read_mem(path: Path) -> np.ndarray:
    return np.array([int(line, 16) for line in path.read_text().split()], dtype=np.uint64)


def lut_square(values: np.ndarray, table: np.ndarray | None = None) -> np.ndarray:
    """Squares of 16-bit values through three table lookups, vectorised."""
    table = product_table() if table is None else table
    v = np.asarray(values, np.int64)
    high, low = v >> 8, v & 0xFF
    low_low = table[(low << 8) | low].astype(np.int64)
    high_low = table[(high << 8) | low].astype(np.int64)
    high_high = table[(high << 8) | high].astype(np.int64)
    return low_low + (high_low << 9) + (high_high << 16)
