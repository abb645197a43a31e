#!/usr/bin/env python3
"""Regenerates the stop-gap tree pair in rtl/init/ (see predstereo.bootstrap)."""

from predstereo.bootstrap import build
from predstereo.paths import INIT_DIR

if __name__ == "__main__":
    print(build(INIT_DIR))
