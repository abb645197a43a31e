"""Per-group statistics of a labelled table: mean errors of both algorithms and who wins."""

from __future__ import annotations

from collections import defaultdict

import numpy as np


def group_summary(rows: list[dict]) -> list[dict]:
    by_group: dict[str, list[dict]] = defaultdict(list)
    for row in rows:
        by_group[row["group"]].append(row)
    out = []
    for group, members in [*sorted(by_group.items()), ("all", rows)]:
        err_a = np.array([float(r["err_a"]) for r in members])
        err_b = np.array([float(r["err_b"]) for r in members])
        labels = np.array([int(r["label"]) for r in members])
        out.append({"group": group, "samples": len(members), "err_a": float(err_a.mean()), "err_b": float(err_b.mean()),
                    "wins_a": int((labels == 0).sum()), "wins_b": int((labels == 1).sum()),
                    "best": float(np.minimum(err_a, err_b).mean())})
    return out


def format_summary(summary: list[dict]) -> str:
    lines = ["| group | samples | A (CNN) 3-px error % | B (SGM) 3-px error % | A wins | B wins | best of both % |",
             "|---|---|---|---|---|---|---|"]
    for s in summary:
        lines.append(f"| {s['group']} | {s['samples']} | {s['err_a']:.2f} | {s['err_b']:.2f} | "
                     f"{s['wins_a']} | {s['wins_b']} | {s['best']:.2f} |")
    return "\n".join(lines)
