# SPDX-License-Identifier: Apache-2.0
"""`make report`: reports/evaluation.json, Markdown tables and PNG figures."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
from sklearn.tree import plot_tree

from ..constants import FEATURE_NAMES
from ..figures import plt, save_figure
from .evaluate import DISTANCES_M, SCHEMES, evaluate, feature_use
from .fit import fit_trees
from .report_sections import extra_sections, learning_curve_figure
from .table import ALL_FEATURES, Table, load_table

PAPER_TABLE3_MEAN = {"MLP": 73.8, "SVM": 74.28, "KNN": 73.1, "LR": 74.8, "AdaBoost": 77.1, "DT": 82.5}
PAPER_TABLE6_MEAN = {"cnn": 11.47, "sgm": 6.19, "cnn_sgm": 7.28, "random": 8.36, "perfect": 4.79, "predict_all": 5.63,
                     "predstereo": 5.02}


def markdown_table(data: dict[str, dict[str, float]], groups: list[str], digits: int = 1, paper: dict | None = None) -> str:
    head = ["method", *groups, "mean"] + (["paper mean"] if paper else [])
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for method, values in data.items():
        cells = [method] + [f"{values[g]:.{digits}f}" for g in groups] + [f"{values['mean']:.{digits}f}"]
        if paper:
            cells.append(f"{paper.get(method, float('nan')):.2f}")
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def bar_chart(data: dict[str, dict[str, float]], groups: list[str], title: str, ylabel: str, path: Path) -> None:
    methods = list(data)
    width = 0.8 / len(methods)
    fig, ax = plt.subplots(figsize=(11, 4.2))
    for i, method in enumerate(methods):
        ax.bar(np.arange(len(groups) + 1) + i * width, [data[method][g] for g in [*groups, "mean"]], width, label=method)
    ax.set_xticks(np.arange(len(groups) + 1) + 0.4 - width / 2, [*groups, "mean"])
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.legend(ncol=len(methods), fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.12))
    save_figure(fig, path)


def safety_figure(buffer: dict[str, dict[str, float]], path: Path) -> None:
    fig, ax = plt.subplots(figsize=(7, 4))
    for scheme in ("cnn", "sgm", "predstereo", "perfect"):
        ax.plot(DISTANCES_M, [buffer[scheme][str(z)] for z in DISTANCES_M], marker="o", label=scheme)
    ax.set_xlabel("distance to the car ahead (m)")
    ax.set_ylabel("cut in the 1.8 s safety buffer (ms)")
    ax.set_title("Safety buffer at 70 km/h, KITTI camera (b = 0.54 m, f = 721 px)")
    ax.legend()
    ax.grid(alpha=0.3)
    save_figure(fig, path)


def feature_figure(table: Table, path: Path) -> None:
    counts = feature_use(table)
    fig, ax = plt.subplots(figsize=(11, 4))
    data = [counts[name] for name in ALL_FEATURES]
    ax.violinplot(data, showmeans=True)
    ax.set_xticks(range(1, len(ALL_FEATURES) + 1), ALL_FEATURES, rotation=30, ha="right")
    ax.set_ylabel("times tested on a sample's path")
    ax.set_title("Feature use on decision paths, depth-5 tree on all features (paper Fig. 1)")
    save_figure(fig, path)


def tree_figure(table: Table, path: Path) -> None:
    fitted = fit_trees(table)
    fig, ax = plt.subplots(figsize=(16, 7))
    plot_tree(fitted.selection, feature_names=list(FEATURE_NAMES), class_names=["CNN", "SGM"], filled=True, fontsize=7, ax=ax,
              impurity=False, proportion=True)
    ax.set_title("The shipped selection tree (rtl/init/sel_*.mem)")
    save_figure(fig, path, dpi=100)


def scene_table(per_scene: dict[str, dict]) -> str:
    lines = ["| scene | samples | CNN wins | SGM wins | cnn | sgm | perfect | predstereo | selection accuracy % |",
             "|---|---|---|---|---|---|---|---|---|"]
    for scene, row in per_scene.items():
        lines.append(f"| {scene} | {row['samples']} | {row['cnn_wins']} | {row['sgm_wins']} | {row['cnn']:.2f} | {row['sgm']:.2f} | "
                     f"{row['perfect']:.2f} | {row['predstereo']:.2f} | {row['selection_accuracy']:.1f} |")
    return "\n".join(lines)


def fine_tuning_lines(split: dict) -> list[str]:
    if split["cnn_on_fine_tuned"] is None:
        return ["No frame of the table is from the scenes the CNN's checkpoint was fine-tuned on."]
    return [f"The CNN's checkpoint was fine-tuned on KITTI 2015 ({', '.join(split['fine_tuned_scenes'])}): its error there "
            f"{split['cnn_on_fine_tuned']:.2f} %, elsewhere {split['cnn_elsewhere']:.2f} % (SGM {split['sgm_on_fine_tuned']:.2f} % "
            f"and {split['sgm_elsewhere']:.2f} %)."]


def percent(value: float | None) -> str:
    return "n/a" if value is None else f"{value:.1f} %"


def confidence_lines(result: dict) -> list[str]:
    low = result["low_conf"]
    return [
        f"Confidence predictor: mean absolute error {result['confidence_mae']:.2f} points against 100 minus the chosen "
        f"algorithm's error ({result['confidence_mae_vs_best']:.2f} against 100 minus the better algorithm's), "
        f"{result['confidence_within_5']:.1f} % within 5 points.",
        f"`low_conf` at CONF_MIN = {low['conf_min']}: {low['flagged']} frames flagged, {low['deserved']} whose chosen algorithm "
        f"is really below {low['conf_min']} % confidence; precision {percent(low['precision'])}, recall {percent(low['recall'])}.",
    ]


def bounds_lines(result: dict) -> list[str]:
    """Per feature set: what a tree that has seen its test frames reaches, beside the held-out tree and the target."""
    b = result["bounds"]
    t6 = result["table6"]
    names = list(b["feature_sets"])
    sets = [b["feature_sets"][name] for name in names]
    held_out = [result["feature_sets"][name]["table6"]["predictor"]["mean"] for name in names]

    def row(label: str, values: list[str]) -> str:
        return f"| {label} | " + " | ".join(values) + " |"

    share = round(100 * b["target_gap_share"])
    lines = [
        row("mean 3-pixel error %", names),
        "|---|" + "---|" * len(names),
        row("the better single algorithm", [f"{min(t6['cnn']['mean'], t6['sgm']['mean']):.2f}"] * len(names)),
        row(f"target (closes {share} % of the gap to the perfect predictor)", [f"{b['target_mean']:.2f}"] * len(names)),
        row("held-out families (the predictor)", [f"{v:.2f}" for v in held_out]),
        row("depth-5 tree trained on the whole table, scored on it",
            [f"{s['depth5_trained_on_test_table']['mean']:.2f}" for s in sets]),
        row("its crucial-frame accuracy", [percent(s["depth5_trained_on_test_table_crucial_accuracy"]) for s in sets]),
        row("depth-5 tree per scene, trained on that scene, scored on it",
            [f"{s['depth5_trained_on_each_test_scene']['mean']:.2f}" for s in sets]),
        row("perfect predictor", [f"{t6['perfect']['mean']:.2f}"] * len(names)),
        "",
        "`low_conf` at CONF_MIN = 50 of a depth-5 confidence tree fitted for its flag on the whole table and scored on it "
        "(the most a held-out one on the same features can hope for), beside the held-out one of the `low_conf` objective:",
        "",
        "| features | in-sample precision | in-sample recall | held-out precision | held-out recall |",
        "|---|---|---|---|---|",
    ]
    for name, bound in zip(names, sets, strict=True):
        low = bound["low_conf_depth5_trained_on_test_table"]
        held = result["low_conf_objectives"].get(name, {}).get("low_conf")
        if low is None or held is None:
            continue
        lines.append(f"| {name} | {percent(low['precision'])} | {percent(low['recall'])} | "
                     f"{percent(held['precision'])} | {percent(held['recall'])} |")
    return lines


def confidence_figure(table: Table, path: Path, mae: dict[str, float]) -> None:
    fig, ax = plt.subplots(figsize=(9, 4))
    groups = table.group_names
    ax.bar(range(len(groups) + 1), [mae[g] for g in [*groups, "mean"]], color="tab:purple")
    ax.set_xticks(range(len(groups) + 1), [*groups, "mean"])
    ax.set_ylabel("mean absolute error (points)")
    ax.set_title("Confidence error per group on held-out families")
    save_figure(fig, path)


def low_conf_figure(sweep: list[dict], path: Path, deserved_below: int) -> None:
    fig, ax = plt.subplots(figsize=(7, 4))
    conf_min = [row["conf_min"] for row in sweep]
    for key in ("precision", "recall"):
        ax.plot(conf_min, [np.nan if row[key] is None else row[key] for row in sweep], marker="o", label=key)
    ax.axvline(deserved_below, color="grey", linestyle=":", label="reset CONF_MIN")
    ax.set_xlabel("CONF_MIN")
    ax.set_ylabel("%")
    ax.set_title(f"low_conf against frames whose chosen algorithm is below {deserved_below} % confidence")
    ax.legend()
    ax.grid(alpha=0.3)
    save_figure(fig, path)


def sweep_line(sweep: list[dict]) -> str:
    cells = [f"{row['conf_min']}: {percent(row['precision'])} / {percent(row['recall'])}" for row in sweep if row["conf_min"] % 10 == 0]
    return "Precision / recall of `low_conf` by CONF_MIN (same truth): " + "; ".join(cells) + "."


def write_reports(table_path: Path, out: Path) -> dict:
    table = load_table(table_path)
    result = evaluate(table)
    out.mkdir(parents=True, exist_ok=True)
    (out / "evaluation.json").write_text(json.dumps(result, indent=2) + "\n")
    groups = table.group_names
    weather = result["unseen_weather"]
    t3_groups = [*groups, "held_out_families"]
    md = [
        "# PredStereo evaluation",
        "",
        f"Table: `{table_path.name}`, {result['samples']} samples of {result['scenes']} scenes in {len(result['families'])} "
        f"scene families, groups {', '.join(groups)}.",
        "Every figure is measured on frames the trees never saw, with hyper-parameters chosen by cross-validation over the",
        "training part's own families inside each fold: on **held-out families** (leave-one-family-out; every crop, scale,",
        "augmentation and sibling view of the test family's scenes is out of the training set; a table without a family",
        "column counts each scene as its own family) unless it says **unseen weather** (leave-one-augmentation-group-out).",
        "",
        "## Table 6 — mean 3-pixel error (%) of each scheme, held-out families",
        "",
        markdown_table({s: result["table6"][s] for s in SCHEMES}, groups, 2, PAPER_TABLE6_MEAN),
        "",
        f"Selection accuracy {result['selection_accuracy']:.1f} % (paper 82.5 %); on the {result['crucial_frames']} crucial "
        f"frames (errors more than {result['crucial_margin']:.0f} points apart) {percent(result['crucial_accuracy'])} (paper 96.6 %).",
        *confidence_lines(result),
        sweep_line(result["low_conf_sweep"]),
        "",
        "Confidence error per group (points): "
        + ", ".join(f"{g} {result['confidence_mae_per_group'][g]:.1f}" for g in [*groups, "mean"]) + ".",
        "Confidence error per scheme (points; the confidence tree asked about the algorithm each Table 6 scheme runs): "
        + ", ".join(f"{s} {v:.1f}" for s, v in result["confidence_mae_per_scheme"].items()) + ".",
        "",
        *fine_tuning_lines(result["cnn_fine_tuning"]),
        "",
        *extra_sections(result),
        "## What these features can reach",
        "",
        *bounds_lines(result),
        "",
        "## Per scene (held-out families)",
        "",
        scene_table(result["per_scene"]),
        "",
        "## Table 6, unseen weather — mean 3-pixel error (%) of each scheme, leave-one-augmentation-group-out",
        "",
        markdown_table({s: result["table6_unseen_weather"][s] for s in SCHEMES}, groups, 2, PAPER_TABLE6_MEAN),
        "",
        f"Selection accuracy {weather['selection_accuracy']:.1f} %; crucial frames {percent(weather['crucial_accuracy'])}; "
        f"confidence MAE {weather['confidence_mae']:.2f} points.",
        "",
        "## Table 3 — selection accuracy (%) of classifiers on B_L, K_L, B_R, K_R",
        "",
        "Per held-out augmentation group (the paper's protocol); `held_out_families` is the accuracy over every frame when",
        "each scene family is held out in turn (`held_out_scenes` in evaluation.json is the same figure).",
        "",
        markdown_table(result["table3"], t3_groups, 1, PAPER_TABLE3_MEAN),
        "",
        "## Safety buffer (ms cut from 1.8 s at 70 km/h, held-out families)",
        "",
        "| scheme | " + " | ".join(f"{z} m" for z in DISTANCES_M) + " |",
        "|---|" + "---|" * len(DISTANCES_M),
        *[f"| {s} | " + " | ".join(f"{result['safety_buffer_ms'][s][str(z)]:.0f}" for z in DISTANCES_M) + " |" for s in SCHEMES],
        "",
        "## Feature use on decision paths (share of samples whose path tests the feature, %)",
        "",
        "| " + " | ".join(ALL_FEATURES) + " |",
        "|" + "---|" * len(ALL_FEATURES),
        "| " + " | ".join(f"{result['feature_use'][f]:.0f}" for f in ALL_FEATURES) + " |",
        "",
    ]
    (out / "evaluation.md").write_text("\n".join(md))
    bar_chart(result["table3"], t3_groups, "Table 3: selection accuracy per held-out group, and over held-out families",
              "accuracy (%)", out / "table3.png")
    bar_chart({s: result["table6"][s] for s in SCHEMES}, groups, "Table 6: mean 3-pixel error per group, held-out families",
              "3-pixel error (%)", out / "table6.png")
    bar_chart({s: result["table6_unseen_weather"][s] for s in SCHEMES}, groups,
              "Table 6, unseen weather: mean 3-pixel error per held-out group", "3-pixel error (%)", out / "table6_unseen_weather.png")
    confidence_figure(table, out / "confidence.png", result["confidence_mae_per_group"])
    low_conf_figure(result["low_conf_sweep"], out / "low_conf.png", result["low_conf"]["conf_min"])
    safety_figure(result["safety_buffer_ms"], out / "safety_buffer.png")
    feature_figure(table, out / "feature_use.png")
    tree_figure(table, out / "selection_tree.png")
    learning_curve_figure(result["learning_curve"], out / "learning_curve.png")
    return result
