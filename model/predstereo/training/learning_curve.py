# SPDX-License-Identifier: Apache-2.0
"""How the held-out error falls with the number of scene families the trees are trained on.

For each size k (2, 4, 8, 16, 32 and all but one, as far as the table has
families) and each of `DRAWS` seeded draws, k families are drawn for
training; the hyper-parameters are chosen by cross-validation over those
k alone, the exported selection tree is run by the golden model on every
family not drawn, and its mean 3-pixel error (mean of the group means, as
in Table 6) is set against the CNN's on the same frames.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from joblib import Parallel, delayed

from ..export import selection_tree
from ..predictor import feature_slots
from .fit import SEED, choose_selection, fit_selection
from .held_out import WORKERS, constant_selection
from .table import Table

SIZES = (2, 4, 8, 16, 32)
DRAWS = 5


def curve_sizes(families: int) -> list[int]:
    """The sizes a table of `families` families allows: each leaves at least one family to test on."""
    return sorted({k for k in SIZES if k < families} | ({families - 1} if families >= 2 else set()))


def draw_families(names: list[str], size: int, draws: int) -> list[list[str]]:
    """`draws` seeded sets of `size` training families; all-but-one draws hold out distinct families."""
    rng = np.random.default_rng([SEED, size])
    if size == len(names) - 1:
        held = rng.permutation(len(names))[: min(draws, len(names))]
        return [sorted(n for i, n in enumerate(names) if i != h) for h in held]
    return [sorted(rng.choice(names, size, replace=False).tolist()) for _ in range(draws)]


def score_draw(table: Table, train_families: list[str], features: Sequence[str]) -> dict[str, float]:
    """Train on the drawn families, test on the rest: the predictor's and the CNN's error there."""
    in_train = np.isin(table.families, train_families)  # type: ignore[arg-type]
    train, test = table.subset(np.flatnonzero(in_train)), table.subset(np.flatnonzero(~in_train))
    params, _ = choose_selection(train, features)
    if len(set(train.label.tolist())) < 2:
        tree = constant_selection(int(train.label[0]))
    else:
        tree = selection_tree(fit_selection(train, params, features), features=features)
    label = tree.evaluate(feature_slots(test.x, test.texture if test.has_texture else None)) & 1
    error = test.per_group(test.chosen_error(label))["mean"]
    cnn = test.per_group(test.err_a)["mean"]
    return {"error": error, "cnn": cnn, "gain": cnn - error}


def summary(size: int, scores: list[dict[str, float]]) -> dict:
    out: dict = {"families": size, "draws": len(scores)}
    for key in ("error", "cnn", "gain"):
        values = np.array([s[key] for s in scores])
        out[f"{key}_mean"] = float(values.mean())
        out[f"{key}_std"] = float(values.std())
    out["errors"] = [round(s["error"], 4) for s in scores]
    return out


def learning_curve(table: Table, feature_sets: dict[str, Sequence[str]], draws: int = DRAWS, workers: int = WORKERS) -> dict:
    """Per feature set, one point per size: mean and standard deviation over the draws (the same draws for every set)."""
    names = table.family_names
    sizes = curve_sizes(len(names))
    tasks = [(name, size, families) for name in feature_sets for size in sizes for families in draw_families(names, size, draws)]
    if workers > 1:
        scores = Parallel(n_jobs=workers)(delayed(score_draw)(table, fams, feature_sets[name]) for name, _, fams in tasks)
    else:
        scores = [score_draw(table, fams, feature_sets[name]) for name, _, fams in tasks]
    curves: dict[str, list[dict]] = {}
    for name in feature_sets:
        curves[name] = [summary(size, [s for (n, k, _), s in zip(tasks, scores, strict=True) if n == name and k == size])
                        for size in sizes]
    return {"sizes": sizes, "draws": draws, "families": len(names),
            "metric": "mean 3-pixel error (%) on the families not drawn (mean of the group means), and the CNN's minus it",
            "sets": curves}
