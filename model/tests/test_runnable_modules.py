# SPDX-License-Identifier: Apache-2.0
"""Every module a user can run with `python -m` answers --help and refuses an unknown argument, both
before it starts any work (a place-and-route run or a regression must not start on a typo)."""

from __future__ import annotations

import subprocess
import sys

import pytest
from predstereo.paths import REPO_ROOT

PACKAGE = REPO_ROOT / "model" / "predstereo"
# Long enough to import a module, far too short for any of the flows behind them.
PROMPT_SECONDS = 60


def runnable_modules() -> list[str]:
    found = []
    for path in sorted(PACKAGE.rglob("*.py")):
        if 'if __name__ == "__main__":' in path.read_text():
            parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
            found.append(".".join(parts))
    return found


def test_the_list_finds_the_flows() -> None:
    modules = runnable_modules()
    assert {"predstereo.perf.fpga", "predstereo.verify.mutation", "predstereo.verify.formal", "predstereo.cli"} <= set(modules)


@pytest.mark.parametrize("module", runnable_modules())
def test_help_and_unknown_arguments(module: str) -> None:
    run = [sys.executable, "-m", module]
    helped = subprocess.run([*run, "--help"], capture_output=True, text=True, cwd=REPO_ROOT, timeout=PROMPT_SECONDS)
    assert helped.returncode == 0, helped.stderr[-1000:]
    assert "usage:" in helped.stdout
    refused = subprocess.run([*run, "--no-such-option"], capture_output=True, text=True, cwd=REPO_ROOT,
                             timeout=PROMPT_SECONDS)
    assert refused.returncode == 2, refused.stderr[-1000:]
    assert refused.stderr.startswith("usage:") and "error:" in refused.stderr
    assert "Traceback" not in refused.stderr
