# SPDX-License-Identifier: Apache-2.0
"""README.md's headline figures are generated from reports/evaluation.json, never typed: a drift test."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from predstereo import readme_gen


def test_readme_headline_matches_the_evaluation_report() -> None:
    assert readme_gen.main(["--check"]) == 0, "README.md's headline block is stale: run python -m predstereo.readme_gen"


def test_the_block_follows_the_report(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    evaluation = json.loads(readme_gen.EVALUATION.read_text())
    evaluation["table6"]["predstereo"]["mean"] = 12.345
    report, readme = tmp_path / "evaluation.json", tmp_path / "README.md"
    report.write_text(json.dumps(evaluation))
    readme.write_text("intro\n" + "\n".join(readme_gen.MARKERS) + "\noutro\n")
    monkeypatch.setattr(readme_gen, "EVALUATION", report)
    monkeypatch.setattr(readme_gen, "README", readme)
    assert readme_gen.main(["--check"]) == 1
    assert readme_gen.main([]) == 0
    text = readme.read_text()
    assert "**12.35**" in text and text.startswith("intro\n") and text.endswith("outro\n")
    assert readme_gen.main(["--check"]) == 0


def test_a_missing_report_is_one_line(tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture) -> None:
    monkeypatch.setattr(readme_gen, "EVALUATION", tmp_path / "none.json")
    assert readme_gen.main(["--check"]) == 2
    assert "make report" in capsys.readouterr().err
