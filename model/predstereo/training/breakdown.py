# SPDX-License-Identifier: Apache-2.0
"""The held-out results broken down by scene, by scene family and by source dataset."""

from __future__ import annotations

import numpy as np

from .table import Table

# Source dataset by scene-name prefix; the motorcycle pair is Middlebury 2014's.
DATASETS = {"KITTI": ("kitti",), "Middlebury": ("middlebury", "motorcycle"), "ETH3D": ("eth3d",)}
OTHER = "other"


def dataset_of(scene: str) -> str:
    for name, prefixes in DATASETS.items():
        if scene.startswith(prefixes):
            return name
    return OTHER


def errors_of(table: Table, mask: np.ndarray, labels: dict[str, np.ndarray]) -> dict[str, float]:
    return {scheme: float(table.chosen_error(labels[scheme])[mask].mean()) for scheme in ("cnn", "sgm", "perfect", "predstereo")}


def wins(table: Table, mask: np.ndarray) -> dict[str, int]:
    return {"samples": int(mask.sum()), "cnn_wins": int((table.label[mask] == 0).sum()), "sgm_wins": int((table.label[mask] == 1).sum())}


def by_column(table: Table, column: np.ndarray, labels: dict[str, np.ndarray]) -> dict[str, dict[str, float | int]]:
    """Who wins on each value of `column` (a scene or a family), and what the held-out predictor made of it."""
    out = {}
    for value in sorted(set(column.tolist())):
        mask = column == value
        row: dict[str, float | int] = {**wins(table, mask), **errors_of(table, mask, labels)}
        row["selection_accuracy"] = float(100 * (labels["predstereo"][mask] == table.label[mask]).mean())
        out[value] = row
    return out


def per_scene(table: Table, labels: dict[str, np.ndarray]) -> dict[str, dict[str, float | int]]:
    return by_column(table, table.scenes, labels)


def per_family(table: Table, labels: dict[str, np.ndarray]) -> dict[str, dict[str, float | int]]:
    out = by_column(table, table.families, labels)  # type: ignore[arg-type]
    for family, row in out.items():
        row["scenes"] = len(set(table.scenes[table.families == family].tolist()))
    return out


def per_dataset(table: Table, labels: dict[str, np.ndarray], set_labels: dict[str, np.ndarray]) -> dict[str, dict]:
    """Per source dataset: how often each algorithm wins, and how often each feature set's held-out tree picks the winner."""
    datasets = np.array([dataset_of(s) for s in table.scenes])
    out = {}
    for name in [*DATASETS, OTHER]:
        mask = datasets == name
        if not mask.any():
            continue
        row: dict = {**wins(table, mask), "scenes": len(set(table.scenes[mask].tolist())),
                     "families": len(set(table.families[mask].tolist()))}  # type: ignore[index]
        row["cnn_win_share"] = float(100 * row["cnn_wins"] / row["samples"])
        row.update(errors_of(table, mask, labels))
        row["picks_winner"] = {s: float(100 * (label[mask] == table.label[mask]).mean()) for s, label in set_labels.items()}
        out[name] = row
    return out
