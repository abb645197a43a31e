#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Regenerates rtl/init/product8x8.mem, the squarer's 65536-entry product table."""

from predstereo.paths import PRODUCT_MEM
from predstereo.squarer import write_product_mem

if __name__ == "__main__":
    write_product_mem(PRODUCT_MEM)
    print(f"wrote {PRODUCT_MEM}")
