# SPDX-License-Identifier: Apache-2.0
"""The verification flows' own machinery: mutants that still apply, the mutation
harness killing one, and the coverage flow on one small bench."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
from predstereo.errors import InputError
from predstereo.paths import REPO_ROOT, RTL_DIR
from predstereo.runners.cocotb_runner import COVERAGE_ENV
from predstereo.toolcheck import missing_coverage_tools
from predstereo.verify import coverage, mutation


@pytest.mark.parametrize("mutant", mutation.mutants(), ids=[m.name for m in mutation.mutants()])
def test_mutant_applies_once(mutant: mutation.Mutant, tmp_path: Path):
    """A mutant whose text is gone (the RTL moved on) would count as a kill of nothing."""
    assert mutant.file in mutation.CHECKS, f"no benches listed for {mutant.file}"
    rtl = mutation.apply(mutant, tmp_path)
    assert (rtl / mutant.file).read_text() != (RTL_DIR / mutant.file).read_text()


@pytest.mark.parametrize(("text", "says"), [
    ("[[mutant]]\nname = 'x'\n", "not a mutant table"),
    ("[[mutant\n", "not a mutant table"),
    ("[[mutant]]\nname='a'\nfile='predstereo_top.v'\nold='x'\nnew='y'\nfault='z'\n" * 2, "used twice"),
    ("[[mutant]]\nname='a'\nfile='nowhere.v'\nold='x'\nnew='y'\nfault='z'\n", "no benches or proofs listed"),
])
def test_a_bad_mutant_table_is_one_line(tmp_path: Path, text: str, says: str):
    table = tmp_path / "mutants.toml"
    table.write_text(text)
    with pytest.raises(InputError, match=says):
        mutation.mutants(table)


def test_the_proof_stage_loads(tmp_path: Path):
    """A mutant the benches miss goes to the proofs: that stage's own imports must resolve (no proof listed: no run)."""
    mutant = mutation.mutants()[0]
    assert mutation.run_proofs(mutant, tmp_path, (), tmp_path) is None


def test_every_checked_file_is_rtl():
    assert set(mutation.CHECKS) <= {p.name for p in RTL_DIR.glob("*.v")}


def test_a_mutant_is_killed(monkeypatch: pytest.MonkeyPatch, tmp_path: Path):
    """The whole harness on one cheap mutant: the dark test without its slot mask fails the dark_detect bench."""
    monkeypatch.setattr(mutation, "WORK_DIR", tmp_path)
    mutant = next(m for m in mutation.mutants() if m.name == "dark_ignores_mask")
    verdict = mutation.judge(mutant)
    assert verdict.killed and "dark_detect" in verdict.killed_by, (tmp_path / mutant.name / "log.txt").read_text()[-2000:]


def test_coverage_record_parsing(tmp_path: Path):
    merged = tmp_path / "merged.dat"
    source = RTL_DIR / "predstereo_dark_detect.v"
    line = "C '\x01t\x02line\x01page\x02v_line/predstereo_dark_detect\x01f\x02{f}\x01l\x0221\x01n\x023\x01o\x02block\x01h\x02TOP.x' {n}\n"
    toggle = ("C '\x01t\x02toggle\x01page\x02v_toggle/predstereo_dark_detect\x01f\x02{f}\x01l\x0214"
              "\x01o\x02dark[{b}]:0->1\x01h\x02TOP.x' {n}\n")
    merged.write_text("# SystemC::Coverage-3\n" + line.format(f=source, n=4) + toggle.format(f=source, b=0, n=2)
                      + toggle.format(f=source, b=1, n=0) + toggle.format(f="/elsewhere/tb.v", b=0, n=0))
    summary = coverage.summarize(coverage.read_points(merged))
    tallies = summary.per_file["rtl/predstereo_dark_detect.v"]
    assert (tallies["line"].points, tallies["line"].hit) == (1, 1)
    assert (tallies["toggle"].points, tallies["toggle"].hit) == (2, 1)
    assert [h.name for h in summary.holes] == ["dark[1]:0->1"]


@pytest.mark.skipif(missing_coverage_tools() is not None, reason=str(missing_coverage_tools()))
def test_coverage_of_one_bench(tmp_path: Path):
    """A coverage build of the register-file bench writes data that verilator_coverage merges and this module reads."""
    env = dict(os.environ, **{COVERAGE_ENV: str(tmp_path / "data")})
    bench = "tb/regs/test_regs.py::test_regs[verilator-0]"
    done = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", bench], cwd=REPO_ROOT, env=env,
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stdout[-2000:]
    coverage.merge(tmp_path / "data", tmp_path / "merged.dat", tmp_path / "cov.info")
    assert "SF:" in (tmp_path / "cov.info").read_text()
    summary = coverage.summarize(coverage.read_points(tmp_path / "merged.dat"))
    # the bench's module and the one primitive it instantiates (its soft-reset copies)
    assert set(summary.per_file) == {"rtl/predstereo_regs.v", "rtl/predstereo_copies.v"}, "only the bench's own modules"
    tallies = summary.per_file["rtl/predstereo_regs.v"]
    assert tallies["line"].points > 0 and tallies["toggle"].points > 0
    assert tallies["line"].pct == 100.0, [h for h in summary.holes if h.kind == "line"]


def test_every_listed_bench_and_proof_exists():
    """A bench id or proof name that no longer exists would let every mutant of its file pass unchecked."""
    from predstereo.verify import formal

    benches = sorted({b for listed, _ in mutation.CHECKS.values() for b in listed})
    done = subprocess.run([sys.executable, "-m", "pytest", "--collect-only", "-q", "-p", "no:cacheprovider", *benches],
                          cwd=REPO_ROOT, capture_output=True, text=True)
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-2000:]
    names = {p.name for p in formal.PROOFS}
    assert {p for _, proofs in mutation.CHECKS.values() for p in proofs} <= names


def test_a_named_test_selects_that_test_alone():
    """cocotb's testcase would take SramControlTest for ControlTest; the runner's filter takes exact names."""
    import re

    from predstereo.runners.cocotb_runner import exact_tests

    pattern = re.compile(exact_tests(["ControlTest", "overflow"]))
    assert pattern.search("test_top.ControlTest") and pattern.search("test_datapath.overflow")
    assert not pattern.search("test_top.SramControlTest") and not pattern.search("test_datapath.area_overflow")
    assert exact_tests(None) is None and exact_tests([]) is None


def test_equiv_names_a_bad_ref_in_one_line():
    done = subprocess.run([sys.executable, "-m", "predstereo.verify.equiv", "no-such-commit"], cwd=REPO_ROOT,
                          capture_output=True, text=True)
    assert done.returncode == 2 and "Traceback" not in done.stderr
    assert done.stderr.strip().splitlines()[-1].startswith("error: git archive no-such-commit")


@pytest.mark.slow
def test_equiv_against_head():
    """The working tree's TEXTURE = 0 area-profile top against HEAD's (the same unless rtl/ has uncommitted changes)."""
    done = subprocess.run([sys.executable, "-m", "predstereo.verify.equiv", "HEAD"], cwd=REPO_ROOT, capture_output=True, text=True)
    assert done.returncode == 0 and "equivalent" in done.stdout, done.stdout + done.stderr[-2000:]
