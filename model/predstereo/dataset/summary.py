# SPDX-License-Identifier: Apache-2.0
"""Per-group and per-scene statistics of a labelled table: mean errors of both algorithms and who wins."""

from __future__ import annotations

from collections import defaultdict

import numpy as np


def summary_by(rows: list[dict], column: str) -> list[dict]:
    """One line per value of `column` (group or scene), and one for all rows."""
    by_key: dict[str, list[dict]] = defaultdict(list)
    for row in rows:
        by_key[row[column]].append(row)
    out = []
    for key, members in [*sorted(by_key.items()), ("all", rows)]:
        err_a = np.array([float(r["err_a"]) for r in members])
        err_b = np.array([float(r["err_b"]) for r in members])
        labels = np.array([int(r["label"]) for r in members])
        out.append({column: key, "samples": len(members), "err_a": float(err_a.mean()), "err_b": float(err_b.mean()),
                    "wins_a": int((labels == 0).sum()), "wins_b": int((labels == 1).sum()),
                    "best": float(np.minimum(err_a, err_b).mean())})
    return out


def format_summary(summary: list[dict], column: str = "group") -> str:
    lines = [f"| {column} | samples | A (CNN) 3-px error % | B (SGM) 3-px error % | A wins | B wins | best of both % |",
             "|---|---|---|---|---|---|---|"]
    for s in summary:
        lines.append(f"| {s[column]} | {s['samples']} | {s['err_a']:.2f} | {s['err_b']:.2f} | "
                     f"{s['wins_a']} | {s['wins_b']} | {s['best']:.2f} |")
    return "\n".join(lines)
