"""Where the project's hardware files live (the package is installed editable from the repo)."""

from __future__ import annotations

from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[2]
RTL_DIR = REPO_ROOT / "rtl"
INIT_DIR = RTL_DIR / "init"
PRODUCT_MEM = INIT_DIR / "product8x8.mem"
BUILD_DIR = REPO_ROOT / "build"


def rtl_sources() -> list[Path]:
    """Every RTL file; each simulator elaborates only what the top level instantiates."""
    return sorted(RTL_DIR.glob("*.v"))
