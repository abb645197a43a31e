# SPDX-License-Identifier: Apache-2.0
"""The product table and the three-lookup squarer model."""

from __future__ import annotations

import numpy as np
from predstereo.paths import PRODUCT_MEM
from predstereo.squarer import lut_square, product_table, read_mem, write_product_mem


def test_three_lookups_square_every_16_bit_value() -> None:
    values = np.arange(1 << 16)
    assert np.array_equal(lut_square(values), values.astype(np.int64) ** 2)


def test_committed_table_is_what_the_generator_writes(tmp_path: object) -> None:
    fresh = tmp_path / "product.mem"  # type: ignore[operator]
    write_product_mem(fresh)
    assert fresh.read_text() == PRODUCT_MEM.read_text()
    table = read_mem(PRODUCT_MEM)
    assert table.size == 65536 and int(table[(200 << 8) | 17]) == 3400
    assert np.array_equal(table, product_table())
