# SPDX-License-Identifier: Apache-2.0
"""rtl/include/predstereo_defs.vh is what predstereo.rtl_defs writes from the timing model and the
constants, the proofs take their latencies from it rather than typing them, and the bound the
end-to-end proof claims is within SPEC's."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from predstereo import rtl_defs, timing
from predstereo.paths import REPO_ROOT

FORMAL = REPO_ROOT / "formal"
RTL = REPO_ROOT / "rtl"


def defines() -> dict[str, str]:
    return dict(re.findall(r"^`define (\w+) (.+)$", rtl_defs.HEADER.read_text(), flags=re.MULTILINE))


def test_header_is_generated():
    assert rtl_defs.main(["--check"]) == 0, "run python -m predstereo.rtl_defs"


def test_check_finds_a_stale_header(tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]):
    stale = tmp_path / "predstereo_defs.vh"
    stale.write_text(rtl_defs.header_text().replace("`define PREDSTEREO_FINALISER_RUN ", "`define PREDSTEREO_FINALISER_RUN 1"))
    monkeypatch.setattr(rtl_defs, "HEADER", stale)
    assert rtl_defs.main(["--check"]) == 1
    assert "stale" in capsys.readouterr().err


@pytest.mark.parametrize("profile", ["SPEED", "AREA"])
def test_latency_bounds_are_the_timing_models(profile: str):
    values = defines()
    assert int(values[f"PREDSTEREO_LATENCY_BOUND_{profile}"]) == timing.latency_bound(profile)
    assert int(values[f"PREDSTEREO_FRONT_CLOCKS_{profile}"]) == timing.front_clocks(profile)
    assert timing.latency_bound(profile) <= timing.SPEC_LATENCY == int(values["PREDSTEREO_SPEC_LATENCY"])


def test_decision_pipe_is_the_timing_models():
    values = defines()
    assert int(values["PREDSTEREO_DECISION_PIPE"].removeprefix("16'h"), 16) == timing.DECISION_PIPE
    assert timing.PARALLEL_PASS_CLOCKS == 1 + timing.decision_tree_latency(timing.DECISION_PIPE)


def test_proofs_type_no_latency():
    """The latency proof's tasks set only the profile; the harnesses read the rest from the header."""
    sby = (FORMAL / "top_latency.sby").read_text()
    for task in ("speed", "area"):
        line = next(text for text in sby.splitlines() if text.startswith(f"{task}: chparam"))
        assert re.findall(r"-set (\w+)", line) == ["PROFILE"]
    for path in (*FORMAL.glob("*.sby"), *FORMAL.glob("*.sv"), *FORMAL.glob("*.v")):
        assert "FINALISER_RUN=" not in path.read_text(), path.name
    for name in ("predictor.sv", "predictor_contract.v"):
        assert "`PREDSTEREO_PREDICTOR_CLOCKS_WALK" in (FORMAL / name).read_text()
    assert "`PREDSTEREO_WAIT_IDLE" in (FORMAL / "top_latency.sv").read_text()


def test_every_file_that_reads_the_header_lists_it():
    """A proof whose sources include the header carries it in its [files]."""
    including = {p.name for p in (*RTL.glob("*.v"), *FORMAL.glob("*.sv"), *FORMAL.glob("*.v"))
                 if '`include "predstereo_defs.vh"' in p.read_text()}
    for sby in FORMAL.glob("*.sby"):
        files = sby.read_text().split("[files]", 1)[1]
        if any(f"/{name}" in files for name in including):
            assert "rtl/include/predstereo_defs.vh" in files, sby.name


def test_profile_defaults_live_in_the_header():
    """No RTL file derives a knob from PROFILE by hand: the header's macros do."""
    for path in RTL.glob("*.v"):
        text = path.read_text()
        assert 'PROFILE == "' not in text, path.name
