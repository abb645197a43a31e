"""Where the project's hardware files live (the package is installed editable from the repo)."""

from __future__ import annotations

import os
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[2]
RTL_DIR = REPO_ROOT / "rtl"
INIT_DIR = RTL_DIR / "init"
PRODUCT_MEM = INIT_DIR / "product8x8.mem"
BUILD_DIR = REPO_ROOT / "build"


# Set to a folder, the simulations read their RTL from there (the mutation check's mutants).
RTL_DIR_ENV = "PREDSTEREO_RTL_DIR"


def rtl_sources() -> list[Path]:
    """Every RTL file; each simulator elaborates only what the top level instantiates."""
    return sorted(Path(os.environ.get(RTL_DIR_ENV) or RTL_DIR).glob("*.v"))
