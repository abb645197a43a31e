# SPDX-License-Identifier: Apache-2.0
"""The docs' measured figures are generated from the committed reports, never typed: a drift test, and
the generator's refusals (a stale block named, a missing report key in one line)."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest
from predstereo import docs_gen
from predstereo.paths import REPO_ROOT


def copy_tree(tmp_path: Path) -> Path:
    """The docs, reports and proofs the generator reads, copied under tmp_path."""
    for block in docs_gen.BLOCKS:
        target = tmp_path / block.doc
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy(REPO_ROOT / block.doc, target)
    shutil.copytree(REPO_ROOT / "formal", tmp_path / "formal", ignore=shutil.ignore_patterns("*.sv", "*.v"))
    (tmp_path / "reports").mkdir()
    for name in docs_gen.WRITERS:
        shutil.copy(REPO_ROOT / "reports" / name, tmp_path / "reports" / name)
    return tmp_path


def test_every_block_matches_the_reports(capsys: pytest.CaptureFixture) -> None:
    status = docs_gen.main(["--check"])
    assert status == 0, f"stale blocks (run python -m predstereo.docs_gen):\n{capsys.readouterr().err}"


def test_every_block_is_in_its_doc() -> None:
    for block in docs_gen.BLOCKS:
        text = (REPO_ROOT / block.doc).read_text()
        assert text.count(block.markers[0]) == 1 and text.count(block.markers[1]) == 1, (block.doc, block.name)


def test_a_stale_block_is_named(tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture) -> None:
    root = copy_tree(tmp_path)
    monkeypatch.setattr(docs_gen, "ROOT", root)
    timing = root / "docs" / "TIMING.md"
    begin = next(b for b in docs_gen.BLOCKS if b.name == "timing fpga").markers[0]
    original = timing.read_text()
    timing.write_text(original.replace(begin, begin + "\na hand-typed 999.9 MHz", 1))
    assert docs_gen.main(["--check"]) == 1
    err = capsys.readouterr().err
    assert "docs/TIMING.md" in err and "'timing fpga'" in err and len(err.strip().splitlines()) == 1
    assert docs_gen.main([]) == 0
    assert timing.read_text() == original
    assert docs_gen.main(["--check"]) == 0


def test_a_report_change_reaches_the_docs(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    root = copy_tree(tmp_path)
    monkeypatch.setattr(docs_gen, "ROOT", root)
    mutation = json.loads((root / "reports" / "mutation.json").read_text())
    mutation["total"] += 1
    (root / "reports" / "mutation.json").write_text(json.dumps(mutation))
    assert docs_gen.main(["--check"]) == 1
    assert docs_gen.main([]) == 0
    expected = f"{mutation['killed']} of {mutation['total']}"
    assert expected in (root / "docs" / "VERIFICATION.md").read_text()
    assert expected in (root / "README.md").read_text()
    assert (root / "docs" / "TIMING.md").read_text() == (REPO_ROOT / "docs" / "TIMING.md").read_text()


def test_a_missing_key_is_one_line(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                   capsys: pytest.CaptureFixture) -> None:
    root = copy_tree(tmp_path)
    monkeypatch.setattr(docs_gen, "ROOT", root)
    fpga = json.loads((root / "reports" / "fpga.json").read_text())
    del fpga["builds"]["SERIAL"]["median_fmax_mhz"]
    (root / "reports" / "fpga.json").write_text(json.dumps(fpga))
    before = {p: p.read_text() for p in root.rglob("*.md")}
    assert docs_gen.main([]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err
    assert "reports/fpga.json" in err and "'median_fmax_mhz'" in err and "builds.SERIAL" in err and "make fpga" in err
    assert {p: p.read_text() for p in root.rglob("*.md")} == before


def test_a_missing_report_is_one_line(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                      capsys: pytest.CaptureFixture) -> None:
    root = copy_tree(tmp_path)
    monkeypatch.setattr(docs_gen, "ROOT", root)
    (root / "reports" / "coverage.json").unlink()
    assert docs_gen.main(["--check"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "reports/coverage.json: missing" in err and "make coverage" in err


def test_the_proofs_are_the_sby_tasks(tmp_path: Path) -> None:
    (tmp_path / "a.sby").write_text("# head\n[tasks]\none tag\ntwo\n\n[options]\nmode prove\ntag: depth 7\n"
                                    "two: mode bmc\n\n[engines]\nsmtbmc yices\n")
    (tmp_path / "b.sby").write_text("[options]\nmode bmc\ndepth 12\n")
    assert docs_gen.proofs(tmp_path) == [docs_gen.Proof("a.one", "prove", 7), docs_gen.Proof("a.two", "bmc", 20),
                                         docs_gen.Proof("b", "bmc", 12)]
    names = {p.name for p in docs_gen.proofs(REPO_ROOT / "formal")}
    assert {"top_latency.speed", "sram_reader.latency2_direct", "dark_detect", "tree"} <= names


def test_unknown_arguments_are_refused() -> None:
    with pytest.raises(SystemExit) as refused:
        docs_gen.main(["--no-such-option"])
    assert refused.value.code == 2
