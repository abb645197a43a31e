# SPDX-License-Identifier: Apache-2.0
"""`make equiv REF=COMMIT`: the default build is the same circuit as at another commit.

    python -m predstereo.verify.equiv REF [--profile AREA|SPEED] [--set NAME=VALUE ...]

Yosys reads predstereo_top at REF (git archive of rtl/) as the gold design and the working tree's
as the gate design, with the same parameters (by default the profile's, and TEXTURE = 0 on the
gate side only when REF has no such parameter), flattens both and proves them equivalent with
equiv_make, equiv_simple and equiv_induct. A change that claims to leave a build untouched (a
parameter whose 0 is "as before") is checked this way; area can move by a few hundred µm² with
no change of function, since ABC's mapping depends on the netlist's order.
"""

from __future__ import annotations

import argparse
import io
import shutil
import subprocess
import sys
import tarfile
from pathlib import Path

from ..errors import InputError
from ..paths import REPO_ROOT
from ..perf.synth import SYNTH_DIR, yosys

WORK = SYNTH_DIR / "equiv"


def read_side(name: str, params: dict[str, str]) -> list[str]:
    sets = " ".join(f"-set {k} {v}" for k, v in params.items())
    return [f"read_verilog -I{name}/include {name}/predstereo_*.v",
            *([f"chparam {sets} predstereo_top"] if sets else []),
            "hierarchy -top predstereo_top", "proc", "flatten", "memory", "opt -fast", "opt_clean",
            f"rename predstereo_top {name}", f"design -stash {name}"]


def unpack_ref(ref: str, folder: Path) -> None:
    done = subprocess.run(["git", "archive", ref, "rtl"], cwd=REPO_ROOT, capture_output=True)
    if done.returncode != 0:
        raise InputError(f"git archive {ref}: {done.stderr.decode(errors='replace').strip()}")
    with tarfile.open(fileobj=io.BytesIO(done.stdout)) as archive:
        archive.extractall(folder / "ref", filter="data")
    shutil.move(str(folder / "ref" / "rtl"), str(folder / "gold"))


def check(ref: str, profile: str, extra: dict[str, str]) -> bool:
    known = subprocess.run(["git", "rev-parse", "--verify", "--quiet", f"{ref}^{{commit}}"], cwd=REPO_ROOT, capture_output=True)
    if known.returncode != 0:
        raise InputError(f"git archive {ref}: no such commit")
    folder = WORK
    shutil.rmtree(folder, ignore_errors=True)
    folder.mkdir(parents=True)
    unpack_ref(ref, folder)
    shutil.copytree(REPO_ROOT / "rtl", folder / "gate")
    (folder / "rtl").symlink_to("gate")  # the init files' default paths
    params = {"PROFILE": f'"{profile}"', **extra}
    gold_params = {k: v for k, v in params.items() if k in (folder / "gold" / "predstereo_top.v").read_text()}
    script = [*read_side("gold", gold_params), *read_side("gate", params),
              "design -copy-from gold -as gold gold", "design -copy-from gate -as gate gate",
              "equiv_make gold gate equiv", "hierarchy -top equiv", "equiv_simple -seq 2", "equiv_induct -seq 2",
              "equiv_status -assert"]
    print(f"proving predstereo_top ({', '.join(f'{k} {v}' for k, v in params.items())}) equal to {ref}'s ...",
          file=sys.stderr, flush=True)
    try:
        yosys("\n".join(script) + "\n", folder, "equiv")
    except InputError:
        return False
    return True


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="python -m predstereo.verify.equiv", description=__doc__.split("\n\n")[0])
    parser.add_argument("ref", help="the commit to compare with")
    parser.add_argument("--profile", choices=("AREA", "SPEED"), default="AREA")
    parser.add_argument("--set", action="append", default=[], metavar="NAME=VALUE", help="a parameter of both sides")
    args = parser.parse_args(argv)
    try:
        extra = dict(item.split("=", 1) for item in args.set)
        same = check(args.ref, args.profile, {"TEXTURE": "0", **extra})
    except (InputError, ValueError) as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    print(f"{'equivalent' if same else 'NOT equivalent (see ' + str(WORK / 'equiv.log') + ')'}: {args.profile} profile against {args.ref}")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
