# SPDX-License-Identifier: Apache-2.0
"""The formal proofs of formal/ (predstereo.verify.formal): the quick ones here, the rest with -m slow;
and mutants: a broken reference and broken RTL lines must make a proof fail."""

from __future__ import annotations

from pathlib import Path

import pytest
from predstereo.verify import formal

MISSING = formal.missing_tools()
pytestmark = pytest.mark.skipif(MISSING is not None, reason=f"formal tools missing: {MISSING}")

WORK = formal.WORK_DIR / "pytest"  # apart from `make formal`'s folders
QUICK = [p for p in formal.PROOFS if p.quick]
SLOW = [p for p in formal.PROOFS if not p.quick]


@pytest.mark.parametrize("proof", QUICK, ids=[p.name for p in QUICK])
def test_quick_proof(proof: formal.Proof):
    outcome = formal.run_proof(proof, WORK)
    assert outcome.status == "PASS", f"{proof.name}: {outcome.status}, see {outcome.log}"


@pytest.mark.slow
@pytest.mark.parametrize("proof", SLOW, ids=[p.name for p in SLOW])
def test_slow_proof(proof: formal.Proof):
    outcome = formal.run_proof(proof, WORK)
    assert outcome.status == "PASS", f"{proof.name}: {outcome.status}, see {outcome.log}"


def mutant(tmp_path: Path, sby: str, source: str, old: str, new: str) -> Path:
    """A copy of formal/SBY whose file SOURCE (as listed in its [files]) has OLD replaced by NEW once."""
    text = (formal.REPO_ROOT / source).read_text()
    assert text.count(old) == 1, f"{old!r} is not unique in {source}"
    copy = tmp_path / Path(source).name
    copy.write_text(text.replace(old, new))
    return formal.mutated_config(sby, source, copy, tmp_path)


def run_mutant(config: Path, task: str | None, name: str) -> formal.Outcome:
    return formal.run_sby(config, task, WORK / "mutants" / name, name)


def test_wrong_reference_sum_fails(tmp_path: Path):
    """The adder-tree reference that forgets the last operand must be refuted."""
    config = mutant(tmp_path, "adder_tree.sby", "formal/adder_tree.sv",
                    "for (k = 0; k < N_INPUTS; k = k + 1)", "for (k = 0; k < N_INPUTS - 1; k = k + 1)")
    assert run_mutant(config, "popcount_default", "adder_tree_short_sum").status == "FAIL"


def test_broken_rtl_line_fails(tmp_path: Path):
    """predstereo_dark_detect with a dropped nibble bit in its dark test must be refuted."""
    config = mutant(tmp_path, "dark_detect.sby", "rtl/predstereo_dark_detect.v",
                    "(upper_or == 4'd0)", "(upper_or[2:0] == 3'd0)")
    assert run_mutant(config, None, "dark_detect_nibble").status == "FAIL"


def test_tready_from_tvalid_fails(tmp_path: Path):
    """A combinational path from s_axis_tvalid to s_axis_tready must stop the top's protocol proof."""
    config = mutant(tmp_path, "top_protocol.sby", "rtl/predstereo_top.v",
                    "assign s_axis_tready = drop_q || (pass_q && dp_tready);",
                    "assign s_axis_tready = drop_q || (pass_q && dp_tready && !s_axis_tvalid);")
    outcome = run_mutant(config, None, "top_tready_from_tvalid")
    assert outcome.status == "ERROR"
    assert outcome.log is not None and "selection is not empty" in outcome.log.read_text()
