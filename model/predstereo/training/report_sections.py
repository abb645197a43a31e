# SPDX-License-Identifier: Apache-2.0
"""The evaluation report's sections beyond the paper's tables: feature sets, learning curve, low_conf per
objective, per dataset and per family; Markdown and the learning-curve figure."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..figures import plt, save_figure

SET_TITLES = {"paper": "paper (B_L, K_L, B_R, K_R)", "texture": "texture (+ T_L, T_R)", "predict_all": "PredictAll (every feature)"}
SET_SCHEMES = ("cnn", "sgm", "cnn_sgm", "random", "perfect", "predictor")


def number(value: float | None, digits: int = 2, suffix: str = "") -> str:
    return "n/a" if value is None else f"{value:.{digits}f}{suffix}"


def feature_sets_table(sets: dict[str, dict]) -> list[str]:
    names = list(sets)
    lines = ["| mean 3-pixel error % | " + " | ".join(SET_TITLES.get(n, n) for n in names) + " |", "|---|" + "---|" * len(names)]

    def row(label: str, cell: object) -> str:
        return f"| {label} | " + " | ".join(cell(sets[n]) if sets[n]["available"] else "n/a" for n in names) + " |"  # type: ignore[operator]

    for scheme in SET_SCHEMES:
        lines.append(row(scheme, lambda s, scheme=scheme: f"{s['table6'][scheme]['mean']:.2f}"))
    lines.append(row("selection accuracy %", lambda s: number(s["selection_accuracy"], 1)))
    lines.append(row("crucial-frame accuracy %", lambda s: number(s["crucial_accuracy"], 1)))
    lines.append(row("gap closed", lambda s: number(None if s["gap_closed"] is None else 100 * s["gap_closed"], 1, " %")))
    missing = [f"`{n}`: {sets[n]['reason']}." for n in names if not sets[n]["available"]]
    return [*lines, *(["", *missing] if missing else [])]


def learning_curve_table(curve: dict) -> list[str]:
    sets = list(curve["sets"])
    head = "| training families | " + " | ".join(f"{s} error % | {s} gain over the CNN" for s in sets) + " |"
    lines = [head, "|---|" + "---|---|" * len(sets)]
    for i, size in enumerate(curve["sizes"]):
        cells = []
        for s in sets:
            point = curve["sets"][s][i]
            cells.append(f"{point['error_mean']:.2f} ± {point['error_std']:.2f} | {point['gain_mean']:+.2f} ± {point['gain_std']:.2f}")
        lines.append(f"| {size} | " + " | ".join(cells) + " |")
    return lines


def learning_curve_figure(curve: dict, path: Path) -> None:
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4))
    for name, points in curve["sets"].items():
        sizes = [p["families"] for p in points]
        for ax, key in ((left, "error"), (right, "gain")):
            mean = np.array([p[f"{key}_mean"] for p in points])
            std = np.array([p[f"{key}_std"] for p in points])
            ax.plot(sizes, mean, marker="o", label=SET_TITLES.get(name, name))
            ax.fill_between(sizes, mean - std, mean + std, alpha=0.2)
    for ax, ylabel in ((left, "held-out mean 3-pixel error (%)"), (right, "gain over the CNN alone (points)")):
        ax.set_xscale("log", base=2)
        ax.set_xticks(curve["sizes"], [str(k) for k in curve["sizes"]])
        ax.minorticks_off()
        ax.set_xlabel("training scene families")
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
        ax.legend()
    right.axhline(0, color="grey", linewidth=0.8)
    fig.suptitle(f"Learning curve: mean ± std over {curve['draws']} draws, scored on the families not drawn")
    save_figure(fig, path)


def low_conf_objectives_table(objectives: dict[str, dict], conf_min: int, samples: int) -> list[str]:
    """The flag per objective, beside the precision of a flag raised at random (the share of frames that deserve it)."""
    lines = [f"| features | objective | confidence MAE | flagged | deserved | precision | precision at random | "
             f"recall (CONF_MIN = {conf_min}) |",
             "|---|---|---|---|---|---|---|---|"]
    for name, per_objective in objectives.items():
        for objective, f in per_objective.items():
            lines.append(f"| {name} | {objective} | {f['confidence_mae']:.2f} | {f['flagged']} | {f['deserved']} | "
                         f"{number(f['precision'], 1, ' %')} | {number(100 * f['deserved'] / samples, 1, ' %')} | "
                         f"{number(f['recall'], 1, ' %')} |")
    return lines


def per_dataset_table(datasets: dict[str, dict]) -> list[str]:
    sets = list(next(iter(datasets.values()))["picks_winner"]) if datasets else []
    lines = ["| dataset | scenes | families | samples | CNN wins | SGM wins | cnn | sgm | perfect | predstereo | "
             + " | ".join(f"{s} picks the winner %" for s in sets) + " |",
             "|---|---|---|---|---|---|---|---|---|---|" + "---|" * len(sets)]
    for name, row in datasets.items():
        lines.append(f"| {name} | {row['scenes']} | {row['families']} | {row['samples']} | {row['cnn_wins']} | {row['sgm_wins']} | "
                     f"{row['cnn']:.2f} | {row['sgm']:.2f} | {row['perfect']:.2f} | {row['predstereo']:.2f} | "
                     + " | ".join(f"{row['picks_winner'][s]:.1f}" for s in sets) + " |")
    return lines


def per_family_table(families: dict[str, dict]) -> list[str]:
    lines = ["| family | scenes | samples | CNN wins | SGM wins | cnn | sgm | perfect | predstereo | selection accuracy % |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for family, row in families.items():
        lines.append(f"| {family} | {row['scenes']} | {row['samples']} | {row['cnn_wins']} | {row['sgm_wins']} | {row['cnn']:.2f} | "
                     f"{row['sgm']:.2f} | {row['perfect']:.2f} | {row['predstereo']:.2f} | {row['selection_accuracy']:.1f} |")
    return lines


def extra_sections(result: dict) -> list[str]:
    """The Markdown of every section this module adds, in report order."""
    conf_min = result["low_conf"]["conf_min"]
    return [
        "## Feature sets — Table 6 side by side (held-out families)",
        "",
        "The predictor column is the held-out tree on each feature set; the paper's four and the six with texture are the",
        "exported integer trees run by the golden model, PredictAll's is scikit-learn on floats. Gap closed =",
        "(better single algorithm − predictor) / (better single algorithm − perfect).",
        "",
        *feature_sets_table(result["feature_sets"]),
        "",
        "## Learning curve (held-out families not drawn)",
        "",
        f"Trees trained on k drawn families ({result['learning_curve']['draws']} seeded draws a point, hyper-parameters by",
        "cross-validation over those k), scored on every family not drawn: mean ± std. `learning_curve.png`. The error",
        "depends on which families are left to test (all-but-one tests a single family a draw); the gain over the CNN on",
        "the same frames is the fair comparison across sizes.",
        "",
        *learning_curve_table(result["learning_curve"]),
        "",
        "## `low_conf` by confidence objective (held-out families)",
        "",
        f"`mae`: the confidence tree of the lowest mean absolute error (the paper's; `make train`'s default and the headline "
        f"above). `low_conf`: the same hardware tree fitted for its flag (`make train CONFIDENCE=low_conf`). A frame deserves "
        f"the flag when 100 minus its chosen algorithm's error is below CONF_MIN = {conf_min}.",
        "",
        *low_conf_objectives_table(result["low_conf_objectives"], conf_min, result["samples"]),
        "",
        "## Per source dataset (held-out families)",
        "",
        *per_dataset_table(result["per_dataset"]),
        "",
        "## Per scene family (held-out families)",
        "",
        *per_family_table(result["per_family"]),
        "",
    ]
