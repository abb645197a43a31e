"""The pytest side of every bench: parameters in, one simulator run per parameter set."""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from predstereo.paths import PRODUCT_MEM
from predstereo.sim.bench import PARAMS_ENV
from predstereo.sim.runner import run_bench

# Knobs that steer the Python side of a bench only, never the RTL.
BENCH_ONLY = {"FULL_KINDS"}


def bench_parameters(**params: Any) -> dict[str, Any]:
    """Module parameters with the product table's absolute path filled in."""
    if params.get("SQUARER", "LUT") == "LUT" and "SQUARER" in params:
        params.setdefault("ROM_FILE", str(PRODUCT_MEM))
    return params


def run(toplevel: str, bench_file: str, sim: str, params: dict[str, Any] | None = None,
        testcase: Sequence[str] | None = None) -> None:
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
