# SPDX-License-Identifier: Apache-2.0
"""Layers point one way: commands/ is the command line, and nothing below it imports from it
(the benches and the library use predstereo.tb, predstereo.runners, predstereo.verify, predstereo.perf and the core)."""

from __future__ import annotations

import re

from predstereo.paths import REPO_ROOT

PACKAGE = REPO_ROOT / "model" / "predstereo"
IMPORT = re.compile(r"^\s*(from\s+(\.+commands|predstereo\.commands)\b|import\s+predstereo\.commands\b)", re.M)


def users_of_commands() -> list[str]:
    found = []
    for path in [*PACKAGE.rglob("*.py"), *(REPO_ROOT / "tb").rglob("*.py"), *(REPO_ROOT / "scripts").rglob("*.py")]:
        relative = path.relative_to(REPO_ROOT)
        if relative.parts[:3] == ("model", "predstereo", "commands") or path == PACKAGE / "cli.py":
            continue
        if IMPORT.search(path.read_text()):
            found.append(str(relative))
    return found


def test_nothing_below_the_cli_imports_commands() -> None:
    assert users_of_commands() == []


def test_the_check_sees_an_import() -> None:
    assert IMPORT.search("from ..commands.sim import simulate\n")
    assert IMPORT.search("from predstereo.commands.sim import top_parameters\n")
    assert not IMPORT.search("from ..runners.top import simulate\n")
