# SPDX-License-Identifier: Apache-2.0
"""The README's headline figures, generated from reports/evaluation.json (make report writes both).

    python -m predstereo.readme_gen          rewrite the generated block
    python -m predstereo.readme_gen --check  exit 1 if the block differs (the test does the same)

The block sits between two marker lines in README.md (regmap_gen's splice); nothing
outside them is touched, so no figure of the evaluation is ever typed by hand.
"""

from __future__ import annotations

import argparse
import json
import sys

from .errors import InputError
from .paths import REPO_ROOT
from .regmap_gen import splice

README = REPO_ROOT / "README.md"
EVALUATION = REPO_ROOT / "reports" / "evaluation.json"
MARKERS = ("<!-- BEGIN headline: generated from reports/evaluation.json (python -m predstereo.readme_gen); do not edit -->",
           "<!-- END headline -->")
SCHEMES = (("cnn", "CNN (PSMNet)"), ("sgm", "SGM (SGBM)"), ("cnn_sgm", "CNN+SGM"), ("random", "random"),
           ("perfect", "perfect"), ("predict_all", "PredictAll"), ("predstereo", "**PredStereo**"))
# The paper's Table 6 (KITTI, Highres), the row the project's figures stand beside.
PAPER = {"cnn": 11.47, "sgm": 6.19, "cnn_sgm": 7.28, "random": 8.36, "perfect": 4.79, "predict_all": 5.63, "predstereo": 5.02}
SET_NAMES = {"paper": "the paper's four features", "texture": "four + texture (T_L, T_R)", "predict_all": "PredictAll's columns"}


def row(label: str, table6: dict[str, dict[str, float]]) -> str:
    cells = [f"**{table6[k]['mean']:.2f}**" if k == "predstereo" else f"{table6[k]['mean']:.2f}" for k, _ in SCHEMES]
    return f"| {label} | " + " | ".join(cells) + " |"


def percent(value: float | None) -> str:
    return "–" if value is None else f"{value:.1f} %"


def block(evaluation: dict) -> str:
    view = "held-out families (leave-one-family-out)"
    lines = [
        f"Measured on the committed table ({evaluation['samples']:,} samples of {evaluation['scenes']} scenes in "
        f"{len(evaluation['families'])} families), every figure on frames whose whole scene family the trees and their "
        "hyper-parameters never saw:",
        "",
        "| mean 3-pixel error % | " + " | ".join(name for _, name in SCHEMES) + " |",
        "|---|" + "---|" * len(SCHEMES),
        row(view, evaluation["table6"]),
        row("unseen weather (leave-one-group-out)", evaluation["table6_unseen_weather"]),
        "| paper (KITTI, Highres) | " + " | ".join(f"{PAPER[k]:.2f}" for k, _ in SCHEMES) + " |",
        "",
        "| feature set (held-out families) | mean 3-pixel error % | selection accuracy | crucial-frame accuracy | gap closed |",
        "|---|---|---|---|---|",
    ]
    for name, result in evaluation["feature_sets"].items():
        if not result.get("available", False):
            lines.append(f"| {SET_NAMES.get(name, name)} | not measured: {result.get('reason', '')} | | | |")
            continue
        mean = result["table6"]["predictor"]["mean"]
        lines.append(f"| {SET_NAMES.get(name, name)} | {mean:.2f} | {percent(result['selection_accuracy'])} | "
                     f"{percent(result['crucial_accuracy'])} | {100 * result['gap_closed']:.0f} % |")
    low = evaluation["low_conf"]
    lines += [
        "",
        f"\"Gap closed\" is the share of the distance from the better single algorithm to the perfect predictor that "
        f"the predictor covers (the paper: 84 %). Crucial frames are the {evaluation['crucial_frames']:,} whose two "
        f"errors differ by more than {evaluation['crucial_margin']:g} points. At the reset CONF_MIN of {low['conf_min']}, "
        f"`low_conf` flags {low['flagged']} frames of the {low['deserved']} that deserve it: precision "
        f"{percent(low['precision'])}, recall {percent(low['recall'])}.",
    ]
    return "\n".join(lines)


def load() -> dict:
    if not EVALUATION.is_file():
        raise InputError(f"{EVALUATION}: missing (make report writes it)")
    try:
        return json.loads(EVALUATION.read_text())
    except ValueError as error:
        raise InputError(f"{EVALUATION}: not JSON ({error})") from None


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="python -m predstereo.readme_gen", description=__doc__.split("\n")[0])
    parser.add_argument("--check", action="store_true", help="exit 1 if README.md's block is out of date; write nothing")
    args = parser.parse_args(argv)
    try:
        text = README.read_text()
        new = splice(text, MARKERS, block(load()), README)
    except (InputError, KeyError) as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    if args.check:
        if new != text:
            print(f"{README}: the headline block is out of date (python -m predstereo.readme_gen)", file=sys.stderr)
            return 1
        return 0
    if new != text:
        README.write_text(new)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
