# SPDX-License-Identifier: Apache-2.0
"""The core (golden model, exporter, register map, training, command line) loads without any simulation
package: a user who retrains trees or checks features needs neither cocotb nor Verilator.

Each check runs in a fresh interpreter whose import system refuses the simulation packages, so a module
that reaches one, however indirectly, fails here and not on that user's machine."""

from __future__ import annotations

import subprocess
import sys
import textwrap

import pytest
from predstereo.paths import REPO_ROOT

PACKAGE = REPO_ROOT / "model" / "predstereo"
# What only simulation needs.
SIMULATION_PACKAGES = ("cocotb", "cocotb_tools", "verilator", "pytest")
# The roles that may import them: the bench components, the runners, the verification and measurement tools.
SIMULATION_ROLES = ("tb", "runners", "verify", "perf")

BLOCKER = textwrap.dedent(f"""
    import importlib.abc, sys

    class Refuse(importlib.abc.MetaPathFinder):
        def find_spec(self, name, path=None, target=None):
            if name.split(".")[0] in {SIMULATION_PACKAGES!r}:
                raise ImportError(f"simulation package {{name}} imported by the core")
            return None

    sys.meta_path.insert(0, Refuse())
    for name in list(sys.modules):
        if name.split(".")[0] in {SIMULATION_PACKAGES!r}:
            del sys.modules[name]
""")


def core_modules() -> list[str]:
    names = []
    for path in sorted(PACKAGE.rglob("*.py")):
        parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
        if len(parts) > 1 and parts[1] in SIMULATION_ROLES:
            continue
        if parts[-1] == "__main__":
            continue
        names.append(".".join(parts[:-1] if parts[-1] == "__init__" else parts))
    return names


def run_blocked(code: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", BLOCKER + textwrap.dedent(code)], capture_output=True, text=True,
                          cwd=REPO_ROOT, timeout=300)


def test_the_blocker_refuses_cocotb() -> None:
    done = run_blocked("import cocotb\n")
    assert done.returncode != 0 and "simulation package cocotb" in done.stderr


def test_the_issue_line_imports_without_cocotb() -> None:
    done = run_blocked("import predstereo.features, predstereo.export\n")
    assert done.returncode == 0, done.stderr


def test_every_core_module_imports_without_simulation_packages() -> None:
    modules = core_modules()
    assert "predstereo.cli" in modules and "predstereo.training.evaluate" in modules
    assert not any(m.startswith("predstereo.tb") for m in modules)
    done = run_blocked("import importlib\n" + "".join(f"importlib.import_module({m!r})\n" for m in modules))
    assert done.returncode == 0, done.stderr[-2000:]


SCENE = REPO_ROOT / "data" / "scenes" / "training"
PAIR = ["--left", str(SCENE / "image_2" / "kitti2015-000045_10.png"), "--right", str(SCENE / "image_3" / "kitti2015-000045_10.png")]


@pytest.mark.parametrize("argv", [["features", *PAIR, "--texture"], ["predict", *PAIR], ["sim", "--help"]])
def test_the_command_line_runs_without_simulation_packages(argv: list[str]) -> None:
    done = run_blocked(f"import sys\nfrom predstereo.cli import main\ntry:\n    sys.exit(main({argv!r}))\n"
                       "except SystemExit as end:\n    sys.exit(end.code)\n")
    assert done.returncode == 0, done.stderr[-2000:]
    assert done.stdout.strip()
