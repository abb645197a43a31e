# SPDX-License-Identifier: Apache-2.0
"""Where the project's hardware files live (the package is installed editable from the repo)."""

from __future__ import annotations

import os
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[2]
RTL_DIR = REPO_ROOT / "rtl"
INIT_DIR = RTL_DIR / "init"
PRODUCT_MEM = INIT_DIR / "product8x8.mem"
BUILD_DIR = REPO_ROOT / "build"

# The CNN's disparity maps take an hour to recompute, so they live outside
# build/ (which `make clean` deletes): $PREDSTEREO_CACHE, else the user's cache folder.
CACHE_ENV = "PREDSTEREO_CACHE"


def disparity_cache_dir() -> Path:
    if os.environ.get(CACHE_ENV):
        return Path(os.environ[CACHE_ENV])
    base = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache")
    return base / "predstereo" / "disparity"


# Set to a folder, the simulations read their RTL from there (the mutation check's mutants).
RTL_DIR_ENV = "PREDSTEREO_RTL_DIR"


def rtl_sources() -> list[Path]:
    """Every RTL file; each simulator elaborates only what the top level instantiates."""
    return sorted(Path(os.environ.get(RTL_DIR_ENV) or RTL_DIR).glob("*.v"))
