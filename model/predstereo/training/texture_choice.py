# SPDX-License-Identifier: Apache-2.0
"""The measurement behind the TEXTURE default: the paper's four features against the six with texture,
held out by scene family, each family's mean error paired across the two sets.

    python -m predstereo.training.texture_choice [--table data/default.csv] [--out reports]

writes reports/texture_decision.json, which docs/ARCHITECTURE.md's "texture choice" block reads.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from ..errors import InputError
from ..paths import REPO_ROOT
from .comparisons import texture_decision
from .confidence import DEFAULT_OBJECTIVE
from .feature_sets import PAPER, TEXTURE, missing_texture_reason
from .held_out import SetPlan, held_out_predictions
from .table import load_table


def measure(table_path: Path) -> dict:
    table = load_table(table_path)
    if not table.has_texture:
        raise InputError(missing_texture_reason(table))
    plans = {"paper": SetPlan(PAPER, (DEFAULT_OBJECTIVE,)), "texture": SetPlan(TEXTURE, (DEFAULT_OBJECTIVE,))}
    print(f"fitting both feature sets on {len(table.family_names)} held-out families ...", file=sys.stderr, flush=True)
    result = texture_decision(table, held_out_predictions(table, "family", plans))
    return {"table": str(table_path), "protocol": "held-out scene families (leave-one-family-out)", **result}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m predstereo.training.texture_choice", description=__doc__.split("\n\n")[0])
    parser.add_argument("--table", type=Path, default=REPO_ROOT / "data" / "default.csv")
    parser.add_argument("--out", type=Path, default=REPO_ROOT / "reports")
    args = parser.parse_args(argv)
    try:
        result = measure(args.table)
    except InputError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "texture_decision.json").write_text(json.dumps(result, indent=2) + "\n")
    print(f"texture gain {result['gain']:+.2f} ± {result['gain_stderr']:.2f} points over {result['families']} families: "
          f"{'better' if result['texture_better'] else 'not better'} by the rule", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
