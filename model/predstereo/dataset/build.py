# SPDX-License-Identifier: Apache-2.0
"""Building the labelled table: samples, both algorithms (cached), 3-pixel errors, features, labels."""

from __future__ import annotations

import csv
import json
import os
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from tqdm import tqdm

from ..errors import InputError
from ..features import pair_features
from ..reference import float_features
from .algorithms import Algorithm
from .augment import GROUPS, augment
from .extra_features import extra_features
from .metrics import three_pixel_error
from .sources import BasePair

SEVERITIES = (1, 2, 3, 4, 5)
COLUMNS = (
    "sample", "group", "seed", "severity", "scene", "family", "base", "width", "height", "B_L", "K_L", "B_R", "K_R", "N",
    "T_L", "T_R", "brightness_L", "dark_pct_L", "brightness_R", "dark_pct_R", "err_a", "err_b", "density_a", "density_b",
    "label", "confidence", "contrast_L", "contrast_R", "homogeneity_L", "homogeneity_R", "ssim", "params",
)


@dataclass(frozen=True)
class Plan:
    base: BasePair
    group: str
    severity: int
    seed: int

    @property
    def name(self) -> str:
        return f"{self.base.name}_{self.group}_s{self.severity}_{self.seed}"


def plan_samples(bases: list[BasePair], seeds_per_group: int, first_seed: int = 1000) -> list[Plan]:
    """Every base once clean, and `seeds_per_group` seeds of every other group.

    Severities cycle 1..5 across the bases as well as the seeds, so that with
    fewer than five seeds a group still meets every severity in the table.
    """
    plans = []
    seed = first_seed
    for index, base in enumerate(bases):
        plans.append(Plan(base, "clean", 0, 0))
        for group in GROUPS[1:]:
            for k in range(seeds_per_group):
                plans.append(Plan(base, group, SEVERITIES[(index * seeds_per_group + k) % len(SEVERITIES)], seed))
                seed += 1
    return plans


class DisparityCache:
    """One .npy per algorithm and input hash; an interrupted build picks up where it stopped."""

    def __init__(self, folder: Path) -> None:
        self.folder = Path(folder)

    def get(self, algorithm: Algorithm, left: np.ndarray, right: np.ndarray, sample: str) -> np.ndarray:
        if algorithm.name.startswith("dir:"):
            return algorithm.compute(left, right, sample)
        path = self.folder / algorithm.name / f"{algorithm.key(left, right)}.npy"
        if path.is_file():
            return np.load(path)
        disparity = algorithm.compute(left, right, sample)
        path.parent.mkdir(parents=True, exist_ok=True)
        partial = path.with_suffix(f".{os.getpid()}.tmp.npy")  # two processes may compute the same pair
        np.save(partial, disparity)
        os.replace(partial, path)  # never leave half a file behind an interrupt
        return disparity


def label_row(plan: Plan, algo_a: Algorithm, algo_b: Algorithm, cache: DisparityCache) -> dict:
    pair = augment(plan.base.left, plan.base.right, plan.group, max(plan.severity, 1), plan.seed)
    disp_a = cache.get(algo_a, pair.left, pair.right, plan.name)
    disp_b = cache.get(algo_b, pair.left, pair.right, plan.name)
    score_a, score_b = three_pixel_error(disp_a, plan.base.truth), three_pixel_error(disp_b, plan.base.truth)
    feats = pair_features(pair.left, pair.right)
    ref_l, ref_r = float_features(pair.left), float_features(pair.right)
    label = int(score_b.error < score_a.error)  # ties go to A
    row = {
        "sample": plan.name, "group": plan.group, "seed": plan.seed, "severity": plan.severity,
        "scene": plan.base.scene or plan.base.name, "family": plan.base.family or plan.base.scene or plan.base.name,
        "base": plan.base.name,
        "width": pair.left.shape[1], "height": pair.left.shape[0],
        "B_L": feats.B_L, "K_L": feats.K_L, "B_R": feats.B_R, "K_R": feats.K_R, "N": feats.N,
        "T_L": feats.T_L, "T_R": feats.T_R,
        "brightness_L": round(ref_l.brightness, 4), "dark_pct_L": round(ref_l.dark_percent, 4),
        "brightness_R": round(ref_r.brightness, 4), "dark_pct_R": round(ref_r.dark_percent, 4),
        "err_a": round(score_a.error, 4), "err_b": round(score_b.error, 4),
        "density_a": round(score_a.density, 2), "density_b": round(score_b.density, 2),
        "label": label, "confidence": round(100.0 - min(score_a.error, score_b.error), 4),
    }
    row.update({k: round(v, 5) for k, v in extra_features(pair.left, pair.right).items()})
    row["params"] = json.dumps(pair.params, sort_keys=True)
    return row


def build_table(plans: list[Plan], algo_a: Algorithm, algo_b: Algorithm, out: Path, cache_dir: Path,
                progress: bool = True) -> list[dict]:
    cache = DisparityCache(cache_dir)
    rows = []
    started = time.monotonic()
    bar = tqdm(plans, desc="samples", unit="sample", disable=not progress, file=sys.stderr)
    try:
        for plan in bar:
            rows.append(label_row(plan, algo_a, algo_b, cache))
            bar.set_postfix_str(plan.name[-28:])
    except KeyboardInterrupt:
        bar.close()
        raise InputError(f"interrupted after {len(rows)} of {len(plans)} samples; their disparities are cached in "
                         f"{cache_dir}, so running the same command again resumes") from None
    bar.close()
    write_csv(out, rows)
    elapsed = time.monotonic() - started
    print(f"wrote {len(rows)} samples to {out} in {elapsed:.0f} s", file=sys.stderr)
    return rows


def write_csv(out: Path, rows: list[dict]) -> None:
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    partial = out.with_suffix(out.suffix + ".partial")
    with open(partial, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=COLUMNS, lineterminator="\n")
        writer.writeheader()
        writer.writerows(rows)
    os.replace(partial, out)


def read_csv(path: Path) -> list[dict]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))
