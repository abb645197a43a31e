# SPDX-License-Identifier: Apache-2.0
"""The pytest side of every bench: parameters in, one simulator run per parameter set."""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import pytest

from ..paths import PRODUCT_MEM
from ..runners.cocotb_runner import run_bench
from ..toolcheck import missing_icarus
from .common import PARAMS_ENV

# Both simulators, the Icarus run only in `make test-all` (-m slow): for variants whose
# Icarus run adds little to the Verilator one.
ICARUS_SLOW = [pytest.param("icarus", marks=pytest.mark.slow), "verilator"]

# Knobs that steer the Python side of a bench only, never the RTL.
BENCH_ONLY = {"FULL_KINDS", "STRIDE", "SLOW_TOP", "FRONT", "SRAM_SEED", "RESET"}


def with_product_table(params: dict[str, Any], mode: str) -> dict[str, Any]:
    """The product table's absolute path, for a squarer in the table mode."""
    return {**params, "ROM_FILE": str(PRODUCT_MEM)} if mode == "LUT" else dict(params)


def bench_parameters(**params: Any) -> dict[str, Any]:
    """Datapath parameters, with the product table filled in when SQUARER is "LUT"."""
    return with_product_table(params, params.get("SQUARER", "LUT"))


def run(toplevel: str, bench_file: str, sim: str, params: dict[str, Any] | None = None,
        testcase: Sequence[str] | None = None) -> None:
    if sim == "icarus" and missing_icarus() is not None:
        pytest.skip(str(missing_icarus()))
    params = dict(params or {})
    rtl_params = {k: v for k, v in params.items() if k not in BENCH_ONLY}
    bench = Path(bench_file)
    run_bench(
        toplevel,
        bench.stem,
        bench.parent,
        sim,
        parameters=rtl_params,
        extra_env={PARAMS_ENV: json.dumps(params)},
        testcase=list(testcase) if testcase else None,
    )
