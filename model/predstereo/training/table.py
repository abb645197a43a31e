# SPDX-License-Identifier: Apache-2.0
"""The labelled table as arrays for training and evaluation.

Tables written before the texture features and scene families lack the
`T_L`, `T_R` and `family` columns: such a table loads, with every scene its
own family and no texture, and asking it for T fails with one line.
"""

from __future__ import annotations

import hashlib
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..constants import FEATURE_NAMES, TEXTURE_NAMES
from ..dataset.build import read_csv
from ..errors import InputError

ALL_FEATURES = (*FEATURE_NAMES, "brightness_L", "dark_pct_L", "brightness_R", "dark_pct_R",
                "contrast_L", "contrast_R", "homogeneity_L", "homogeneity_R", "ssim")
INTEGER_FEATURES = (*FEATURE_NAMES, *TEXTURE_NAMES)


@dataclass(frozen=True)
class Table:
    names: list[str]
    groups: np.ndarray      # augmentation group of each sample
    scenes: np.ndarray      # the scene each sample was cut, scaled and augmented from
    x: np.ndarray           # (n, 4) integer hardware features
    x_all: np.ndarray       # (n, 13) every feature PredictAll may use
    err_a: np.ndarray
    err_b: np.ndarray
    label: np.ndarray       # 1 when B (SGM) is strictly better
    confidence: np.ndarray  # 100 - error of the better algorithm
    digest: str
    families: np.ndarray | None = None  # the scene family of each sample; None: every scene its own
    texture: np.ndarray | None = None   # (n, 2) T_L, T_R; None when the table predates them
    has_family_column: bool = False     # whether `families` came from the table or fell back to the scenes
    source: str = field(default="the table", compare=False)

    def __post_init__(self) -> None:
        if self.families is None:
            object.__setattr__(self, "families", self.scenes)

    @property
    def family_names(self) -> list[str]:
        return sorted(set(self.families.tolist()))  # type: ignore[union-attr]

    @property
    def has_texture(self) -> bool:
        return self.texture is not None

    def matrix(self, features: Sequence[str]) -> np.ndarray:
        """The named feature columns; integers when all are hardware features, else floats."""
        if tuple(features) == FEATURE_NAMES:
            return self.x
        columns = [self.column(name) for name in features]
        if all(name in INTEGER_FEATURES for name in features):
            return np.column_stack(columns).astype(np.int64)
        return np.column_stack(columns).astype(np.float64)

    def column(self, name: str) -> np.ndarray:
        if name in FEATURE_NAMES:
            return self.x[:, FEATURE_NAMES.index(name)]
        if name in TEXTURE_NAMES:
            if self.texture is None:
                raise InputError(f"{self.source}: no column {name} (the texture features); rebuild the table with make dataset")
            return self.texture[:, TEXTURE_NAMES.index(name)]
        if name in ALL_FEATURES:
            return self.x_all[:, ALL_FEATURES.index(name)]
        raise InputError(f"{self.source}: {name!r} is not a feature of the table (known: {', '.join((*ALL_FEATURES, *TEXTURE_NAMES))})")

    @property
    def group_names(self) -> list[str]:
        return sorted(set(self.groups.tolist()))

    @property
    def scene_names(self) -> list[str]:
        return sorted(set(self.scenes.tolist()))

    @property
    def gap(self) -> np.ndarray:
        """How much choosing wrong costs on each sample, in 3-pixel-error points."""
        return np.abs(self.err_a - self.err_b)

    def chosen_error(self, label: np.ndarray) -> np.ndarray:
        return np.where(label == 1, self.err_b, self.err_a)

    def per_group(self, values: np.ndarray) -> dict[str, float]:
        """Mean per augmentation group, and `mean`: the mean of the group means (every weather counts once)."""
        out = {g: float(values[self.groups == g].mean()) for g in self.group_names}
        out["mean"] = float(np.mean([out[g] for g in self.group_names]))
        return out

    def crucial_accuracy(self, label: np.ndarray, margin: float) -> float | None:
        """Accuracy (%) on the frames whose two errors are more than `margin` points apart."""
        crucial = self.gap > margin
        return float(100 * (label[crucial] == self.label[crucial]).mean()) if crucial.any() else None

    def subset(self, index: np.ndarray) -> Table:
        return Table([self.names[i] for i in index], self.groups[index], self.scenes[index], self.x[index], self.x_all[index],
                     self.err_a[index], self.err_b[index], self.label[index], self.confidence[index], self.digest,
                     self.families[index], None if self.texture is None else self.texture[index],  # type: ignore[index]
                     self.has_family_column, self.source)


def load_table(path: Path) -> Table:
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: no such file (build it with make dataset)")
    try:
        rows = read_csv(path)
        if not rows:
            raise InputError(f"{path}: the table has no samples")
        has_family = "family" in rows[0]
        has_texture = all(name in rows[0] for name in TEXTURE_NAMES)
        table = Table(
            names=[r["sample"] for r in rows],
            groups=np.array([r["group"] for r in rows]),
            scenes=np.array([r["scene"] for r in rows]),
            x=np.array([[int(r[k]) for k in FEATURE_NAMES] for r in rows], np.int64),
            x_all=np.array([[float(r[k]) for k in ALL_FEATURES] for r in rows], np.float64),
            err_a=np.array([float(r["err_a"]) for r in rows]),
            err_b=np.array([float(r["err_b"]) for r in rows]),
            label=np.array([int(r["label"]) for r in rows], np.int64),
            confidence=np.array([float(r["confidence"]) for r in rows]),
            digest=hashlib.sha256(path.read_bytes()).hexdigest(),
            families=np.array([r["family"] or r["scene"] for r in rows]) if has_family else None,
            texture=np.array([[int(r[k]) for k in TEXTURE_NAMES] for r in rows], np.int64) if has_texture else None,
            has_family_column=has_family,
            source=str(path),
        )
    except KeyError as error:
        raise InputError(f"{path}: not a PredStereo dataset table (no column {error})") from None
    except ValueError as error:
        raise InputError(f"{path}: a value does not parse ({error})") from None
    if len(table.group_names) < 2:
        raise InputError(f"{path}: the evaluation needs at least two augmentation groups, the table has {table.group_names}")
    return table
