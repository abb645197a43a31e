# SPDX-License-Identifier: Apache-2.0
"""Runs the `predstereo` command line as a user would, in a subprocess."""

from __future__ import annotations

import subprocess
import sys


def predstereo(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "predstereo", *args], capture_output=True, text=True, timeout=900)
