# SPDX-License-Identifier: Apache-2.0
"""The pytest side of every bench: parameters in, one simulator run per parameter set."""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import pytest
from predstereo.paths import PRODUCT_MEM
from predstereo.sim.bench import PARAMS_ENV
from predstereo.sim.runner import run_bench
from predstereo.toolcheck import missing_icarus

# Both simulators, the Icarus run only in `make test-all` (-m slow): for variants whose
# Icarus run adds little to the Verilator one.
ICARUS_SLOW = [pytest.param("icarus", marks=pytest.mark.slow), "verilator"]

# Knobs that steer the Python side of a bench only, never the RTL.
BENCH_ONLY = {"FULL_KINDS", "STRIDE", "SLOW_TOP", "FRONT", "SRAM_SEED", "RESET"}


def pack(values: Sequence[int], width: int) -> int:
    """Values as one bus word, element i in bits [width*i +: width]."""
    return sum(int(v) << (width * i) for i, v in enumerate(values))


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
