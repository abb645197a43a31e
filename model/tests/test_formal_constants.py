# SPDX-License-Identifier: Apache-2.0
"""The end-to-end latency proof's constants (formal/*.sby, the contracts) are the timing
model's (predstereo.timing), and the bound it proves is within SPEC's."""

from __future__ import annotations

import re

import pytest
from predstereo import timing
from predstereo.paths import REPO_ROOT

FORMAL = REPO_ROOT / "formal"


def chparams(task: str) -> dict[str, str]:
    """The `chparam -set` values formal/top_latency.sby gives TASK."""
    lines = (FORMAL / "top_latency.sby").read_text().splitlines()
    line = next(text for text in lines if text.startswith(f"{task}: chparam"))
    return dict(re.findall(r"-set (\w+) (\S+)", line))


def defined_run(sby: str) -> int:
    return int(re.search(r"-DFINALISER_RUN=(\d+)", (FORMAL / sby).read_text()).group(1))


def test_finaliser_run_is_the_timing_models():
    assert defined_run("finaliser.sby") == timing.FINALISER_RUN
    assert defined_run("top_latency.sby") == timing.FINALISER_RUN


@pytest.mark.parametrize("task, profile", [("speed", "SPEED"), ("area", "AREA")])
def test_top_latency_constants(task: str, profile: str):
    values = chparams(task)
    assert values["PROFILE"] == f'"{profile}"'
    assert int(values["FRONT_CLOCKS"]) == timing.front_clocks(profile)
    assert int(values["PREDICTOR_CLOCKS"]) == timing.predictor_clocks(timing.default_tree(profile))
    assert int(values["BOUND"]) == timing.latency_bound(profile)
    assert timing.latency_bound(profile) <= timing.SPEC_LATENCY


def test_harness_wait_is_the_timing_models():
    harness = (FORMAL / "top_latency.sv").read_text()
    assert int(re.search(r"WAIT_IDLE = (\d+);", harness).group(1)) == timing.WAIT_IDLE


def test_predictor_contract_latency():
    contract = (FORMAL / "predictor_contract.v").read_text()
    walk, parallel = map(int, re.search(r'\(TREE == "WALK"\) \? (\d+) : (\d+)', contract).groups())
    assert walk == timing.predictor_clocks("WALK")
    assert parallel == timing.predictor_clocks("PARALLEL")
