# SPDX-License-Identifier: Apache-2.0
"""Every source and build file says its licence, and the tree is REUSE-compliant (README: Licence)."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from predstereo.paths import REPO_ROOT

SOURCE_SUFFIXES = {".py", ".v", ".sv", ".vh", ".sby", ".sh", ".toml"}
BUILD_NAMES = {"Makefile", "run"}
# Spelled in two parts so that this file's own text is not read as a licence tag by reuse.
TAG = "SPDX-License-" + "Identifier:"


def tracked_files() -> list[Path]:
    done = subprocess.run(["git", "ls-files"], cwd=REPO_ROOT, capture_output=True, text=True)
    if done.returncode != 0:
        pytest.skip("not a git checkout")
    return [REPO_ROOT / name for name in done.stdout.split()]


def test_every_source_and_build_file_has_an_spdx_header() -> None:
    sources = [p for p in tracked_files() if p.suffix in SOURCE_SUFFIXES or p.name in BUILD_NAMES]
    assert len(sources) > 100
    missing = [str(p.relative_to(REPO_ROOT)) for p in sources
               if TAG not in "".join(p.read_text().splitlines(keepends=True)[:2])]
    assert not missing, f"no {TAG} in the first two lines: {missing}"


def test_reuse_lint_is_clean() -> None:
    reuse = Path(sys.executable).with_name("reuse")
    if not reuse.exists() and shutil.which("reuse") is None:
        pytest.skip("reuse is not installed: pip install -e '.[dev]'")
    done = subprocess.run([str(reuse) if reuse.exists() else "reuse", "lint"], cwd=REPO_ROOT, capture_output=True, text=True)
    assert done.returncode == 0, done.stdout[-3000:]
