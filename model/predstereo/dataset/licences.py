# SPDX-License-Identifier: Apache-2.0
"""Which shipped scenes carry no non-commercial or share-alike terms (REUSE.toml, README: Licence)."""

from __future__ import annotations

import json

from .sources import SCENES_DIR

# The motorcycle pair is Middlebury 2014, bundled with scikit-image.
MOTORCYCLE = "motorcycle"


def free_scenes() -> set[str]:
    """Scenes whose licence only asks for a citation: the Middlebury ones, the motorcycle pair among them."""
    manifest = json.loads((SCENES_DIR / "manifest.json").read_text())
    return {MOTORCYCLE} | {s["name"] for s in manifest["scenes"] if s["license"].startswith("Middlebury")}
