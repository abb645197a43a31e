# SPDX-License-Identifier: Apache-2.0
"""The docs' measured figures, generated from the reports the flows write, so none is typed by hand.

    python -m predstereo.docs_gen          rewrite every generated block
    python -m predstereo.docs_gen --check  exit 1 naming each stale file and block; write nothing

Why: figures typed into the docs after each run drifted apart (three simulation speeds, three
proof counts, an Fmax older than its report). Every figure that comes from a flow now sits
between two marker lines (regmap_gen's splice, as readme_gen does for the headline), made here
from reports/fpga.json (make fpga), area.json (make area), bench.json (make bench),
coverage.json (make coverage), mutation.json (make mutation) and the tasks of formal/*.sby.
Nothing outside the markers is touched. A missing report or key is one line, exit status 2.
"""

from __future__ import annotations

import argparse
import json
import re
import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from .errors import InputError
from .paths import REPO_ROOT
from .regmap_gen import splice
from .timing import SPEC_LATENCY, latency_bound

# Everything is read and written under ROOT (the tests point it at a copy).
ROOT = REPO_ROOT
PROG = "python -m predstereo.docs_gen"
# The flow that writes each report, for the message when one is missing.
WRITERS = {"fpga.json": "make fpga", "area.json": "make area", "bench.json": "make bench",
           "texture_decision.json": "python -m predstereo.training.texture_choice",
           "coverage.json": "make coverage", "mutation.json": "make mutation", "gls.json": "make gls"}
PAPER_AREA_UM2 = 2859      # the paper's Table 4: the block at TSMC 16 nm
SKY130_NM = 130            # sky130's drawn feature size, for the ideal (16/L)^2 scaling
TARGET_NM = 16
KITTI_FRAME = "1242x375"        # the frame the paper times (10 ms), and the golden model's timed pair
# reports/fpga.json's build names, as the docs call them.
BUILD_LABELS = {
    "SERIAL": "speed profile (default, SQUARER SERIAL)",
    "SERIAL, speed grade 8": "speed profile, grade 8",
    "area profile": "area profile (the ASIC build)",
    "MUL": "speed profile, SQUARER MUL",
    "LUT": "speed profile, SQUARER LUT (table in block RAM)",
    "SRAM reader": "SRAM reader alone (ring form, READ_LATENCY 1)",
    "SRAM front end, speed profile": "predstereo_sram_top, speed profile, READ_LATENCY 1",
    "texture": "speed profile, TEXTURE 1 (SPEC section 8)",
    "texture, area profile": "area profile, TEXTURE 1",
}
# The other builds the README names, and how.
README_BUILDS = {"area profile": "area profile", "MUL": "MUL", "LUT": "LUT"}
SRAM_BUILD = "SRAM front end, speed profile"
SRAM_READER_BUILD = "SRAM reader"
TEXTURE_BUILD = "texture"
GRADE8_BUILD = "SERIAL, speed grade 8"
# reports/area.json's parts the summaries compare.
AREA_PROFILE = "whole block, area profile"
SPEED_PROFILE = "whole block, speed profile"
REGISTER_FILE = "register file"
SQUARERS = ("squarer SERIAL", "squarer MUL", "squarer LUT (with the 65536x16 table)")
READER_RING = "SRAM reader, READ_LATENCY 1"
READER_BYPASS = "SRAM reader, READ_LATENCY 1, ISSUE_AHEAD 0"
WRAPPED = {"area": "whole block with SRAM front end, area profile", "speed": "whole block with SRAM front end, speed profile"}
# How many near-critical groups of each seed TIMING.md shows (reports/fpga.json has them all).
WORST_GROUPS = 3
WRAPPED_GROUPS = 2
ICARUS_FRAME = "320x240"   # perf/clocks_per_frame.py measures Icarus on this frame


# ------------------------------------------------------------------ inputs
class Report(dict):
    """A JSON object that, asked for a key it lacks, names its file and the key's path in one line."""

    def __init__(self, data: dict, file: str, where: str) -> None:
        super().__init__(data)
        self.file, self.where = file, where

    def __missing__(self, key: str) -> Any:
        place = f" in {self.where}" if self.where else ""
        raise InputError(f"{self.file}: no key {key!r}{place} ({WRITERS.get(Path(self.file).name, 'its flow')} writes it)")


def wrap(value: Any, file: str, where: str = "") -> Any:
    if isinstance(value, dict):
        return Report({k: wrap(v, file, f"{where}.{k}" if where else k) for k, v in value.items()}, file, where)
    if isinstance(value, list):
        return [wrap(v, file, f"{where}[{i}]") for i, v in enumerate(value)]
    return value


@dataclass(frozen=True)
class Proof:
    name: str    # "<sby file>.<task>", or the file alone when it has no tasks
    mode: str    # sby's mode: prove (k-induction), bmc, cover, live
    depth: int


def sby_tasks(path: Path) -> list[tuple[str, set[str]]]:
    """The tasks of a .sby file with their tags; [("", set())] for a file without a [tasks] section."""
    tasks: list[tuple[str, set[str]]] = []
    for line in sby_section(path, "tasks"):
        if line == "--":
            continue
        if ":" in line:
            names, tags = line.split(":", 1)
            tasks += [(name, set(tags.split())) for name in names.split()]
        else:
            first, *tags = line.split()
            tasks.append((first, set(tags)))
    return tasks or [("", set())]


def sby_section(path: Path, name: str) -> list[str]:
    lines, inside = [], False
    for raw in path.read_text().splitlines():
        line = raw.strip()
        if line.startswith("[") and line.endswith("]"):
            inside = line[1:-1].split()[0] == name if line[1:-1].split() else False
            continue
        if inside and line and not line.startswith("#"):
            lines.append(line)
    return lines


PREFIX = re.compile(r"^((?:~?\w+\s*)+):\s*(.*)$")


def sby_options(path: Path, task: str, tags: set[str]) -> dict[str, str]:
    """[options] as they apply to one task: a line prefixed `name:` applies when name is the task or a tag."""
    options: dict[str, str] = {}
    names = {task} | tags
    for line in sby_section(path, "options"):
        prefixed = PREFIX.match(line)
        if prefixed:
            wanted = prefixed.group(1).split()
            if not any((w[1:] not in names) if w.startswith("~") else (w in names) for w in wanted):
                continue
            line = prefixed.group(2)
        key, _, value = line.partition(" ")
        options[key] = value.strip()
    return options


def proofs(formal_dir: Path) -> list[Proof]:
    """Every SymbiYosys proof of formal/: one per task of each .sby file, or the file alone."""
    files = sorted(formal_dir.glob("*.sby"))
    if not files:
        raise InputError(f"{formal_dir}: no .sby files")
    found = []
    for path in files:
        for task, tags in sby_tasks(path):
            options = sby_options(path, task, tags)
            name = f"{path.stem}.{task}" if task else path.stem
            if "mode" not in options:
                raise InputError(f"{path}: no mode for {name}")
            try:
                depth = int(options.get("depth", "20"))  # sby's default depth
            except ValueError:
                raise InputError(f"{path}: depth of {name} is not a number") from None
            found.append(Proof(name, options["mode"], depth))
    return found


class Inputs:
    """The reports and the proof list under a root, each read once."""

    def __init__(self, root: Path) -> None:
        self.root = root
        self.cache: dict[str, Any] = {}

    def report(self, name: str) -> Report:
        if name not in self.cache:
            path = self.root / "reports" / name
            shown = f"reports/{name}"
            if not path.is_file():
                raise InputError(f"{shown}: missing ({WRITERS.get(name, 'its flow')} writes it)")
            try:
                self.cache[name] = wrap(json.loads(path.read_text()), shown)
            except ValueError as error:
                raise InputError(f"{shown}: not JSON ({error})") from None
        return self.cache[name]

    def proofs(self) -> list[Proof]:
        if "proofs" not in self.cache:
            self.cache["proofs"] = proofs(self.root / "formal")
        return self.cache["proofs"]


# -------------------------------------------------------------- formatting
def whole(value: float | None) -> str:
    return "–" if value is None else f"{value:,.0f}"


def mhz(value: float | None) -> str:
    return "–" if value is None else f"{value:.1f}"


def pct(value: float | None) -> str:
    return "–" if value is None else f"{value:.1f}"


def ratio(a: float, b: float) -> str:
    return f"{a / b:.1f}x"


def table(header: list[str], rows: list[list[str]], align: list[str] | None = None) -> list[str]:
    rule = align or ["---"] * len(header)
    return ["| " + " | ".join(header) + " |", "|" + "|".join(rule) + "|", *("| " + " | ".join(r) + " |" for r in rows)]


# -------------------------------------------------------------- FPGA flow
def period_ns(fpga: Report) -> float:
    return 1000 / fpga["target_mhz"]


def seeds(build: Report) -> list[float | None]:
    return [run["fmax_mhz"] for run in build["runs"]]


def met(build: Report, target: float) -> tuple[int, int]:
    values = seeds(build)
    return sum(1 for v in values if v is not None and v >= target), len(values)


def fpga_block(inputs: Inputs) -> str:
    fpga = inputs.report("fpga.json")
    target = fpga["target_mhz"]
    rows = []
    notes: list[str] = []
    for name, build in fpga["builds"].items():
        res = build["resources"]
        hit, total = met(build, target)
        label = BUILD_LABELS.get(name, name)
        if build.get("note"):
            if build["note"] not in notes:
                notes.append(build["note"])
            label += f" [{notes.index(build['note']) + 1}]"
        worst = build.get("min_fmax_mhz", min((v for v in seeds(build) if v), default=None))
        rows.append([label, f"`{build.get('top', fpga['top'])}`", str(build["speed_grade"]), whole(res["LUT4"]),
                     whole(res["FF"]), whole(res["EBR"]), whole(res["DSP"]), " / ".join(mhz(v) for v in seeds(build)),
                     mhz(build["median_fmax_mhz"]), mhz(worst), f"{hit} of {total}"])
    speed = fpga["builds"][fpga["fmax_build"]]
    hit, total = met(speed, target)
    verdict = "met on every seed" if hit == total else f"not met: {hit} of {total} seeds reach{'es' if hit == 1 else ''} it"
    lines = [f"{fpga['device']}, target {target} MHz ({period_ns(fpga):.1f} ns), one run per placement seed:", ""]
    lines += table(["build", "top", "grade", "LUT4", "FF", "EBR", "DSP", "Fmax per seed (MHz)", "median", "worst",
                    f"seeds ≥ {target} MHz"], rows)
    lines += ["", f"The speed profile's target, {target} MHz at grade {speed['speed_grade']} on every seed, is {verdict} "
              f"(median {mhz(fpga['fmax_mhz'])} MHz, worst seed {mhz(fpga['min_fmax_mhz'])} MHz)."]
    if notes:
        lines += ["", *(f"[{i}] {note}." for i, note in enumerate(notes, 1))]
    return "\n".join(lines)


def near_critical_rows(build: Report, limit: int | None = None) -> list[list[str]]:
    rows = []
    for run in build["runs"]:
        groups = run["near_critical"][:limit] if limit else run["near_critical"]
        for group in groups:
            rows.append([str(run["seed"]), mhz(run["fmax_mhz"]), f"`{group['from']}`", f"`{group['to']}`",
                         f"{group['worst_ns']:.2f}", str(group["endpoints"])])
        if not groups:
            rows.append([str(run["seed"]), mhz(run["fmax_mhz"]), "none within 0.4 ns of the period", "", "", ""])
    return rows


def timing_block(inputs: Inputs) -> str:
    fpga = inputs.report("fpga.json")
    speed = fpga["builds"][fpga["fmax_build"]]
    period = period_ns(fpga)
    worst = []
    for run in speed["runs"]:
        over = [g for g in run["near_critical"] if g["worst_ns"] > period]
        worst.append(f"seed {run['seed']} {mhz(run['fmax_mhz'])} MHz ({len(over)} group{'s' if len(over) != 1 else ''} "
                     f"over {period:.1f} ns)")
    lines = [f"Speed profile (`{fpga['fmax_build']}`), grade {speed['speed_grade']}, target {fpga['target_mhz']} MHz: "
             + "; ".join(worst) + f". Median {mhz(fpga['fmax_mhz'])} MHz, worst {mhz(fpga['min_fmax_mhz'])} MHz; at grade "
             f"{fpga['builds'][GRADE8_BUILD]['speed_grade']}: " + " / ".join(mhz(v) for v in seeds(fpga["builds"][GRADE8_BUILD]))
             + " MHz.", "",
             f"The {WORST_GROUPS} worst register-to-register groups of each seed (all groups within 0.4 ns of the "
             "period are in `near_critical`):", ""]
    lines += table(["seed", "Fmax MHz", "from", "to", "ns", "endpoints"], near_critical_rows(speed, WORST_GROUPS))
    return "\n".join(lines)


def timing_sram_block(inputs: Inputs) -> str:
    fpga = inputs.report("fpga.json")
    reader, wrapped = fpga["builds"][SRAM_READER_BUILD], fpga["builds"][SRAM_BUILD]
    lines = [f"The reader alone (ring form, READ_LATENCY 1): {' / '.join(mhz(v) for v in seeds(reader))} MHz; "
             f"`predstereo_sram_top` around the speed profile: {' / '.join(mhz(v) for v in seeds(wrapped))} MHz "
             f"(seeds {', '.join(str(r['seed']) for r in wrapped['runs'])}, grade {wrapped['speed_grade']}). "
             f"The wrapped block's {WRAPPED_GROUPS} worst groups of each seed:", ""]
    lines += table(["seed", "Fmax MHz", "from", "to", "ns", "endpoints"], near_critical_rows(wrapped, WRAPPED_GROUPS))
    return "\n".join(lines)


TEXTURE_GROUPS = 4


def timing_texture_block(inputs: Inputs) -> str:
    fpga = inputs.report("fpga.json")
    build = fpga["builds"][TEXTURE_BUILD]
    period = period_ns(fpga)
    over = [f"{len([g for g in run['near_critical'] if g['worst_ns'] > period])} of {len(run['near_critical'])}"
            for run in build["runs"]]
    lines = [f"Speed profile with `TEXTURE` = 1, grade {build['speed_grade']}: {' / '.join(mhz(v) for v in seeds(build))} MHz "
             f"(worst {mhz(fpga['texture_min_fmax_mhz'])} MHz; of the groups listed per seed, {' / '.join(over)} are over "
             f"{period:.1f} ns). The {TEXTURE_GROUPS} worst groups of each seed:", ""]
    lines += table(["seed", "Fmax MHz", "from", "to", "ns", "endpoints"], near_critical_rows(build, TEXTURE_GROUPS))
    return "\n".join(lines)


# -------------------------------------------------------------- area flow
def scaled(um2: float) -> float:
    return um2 * (TARGET_NM / SKY130_NM) ** 2


def area_block(inputs: Inputs) -> str:
    area = inputs.report("area.json")
    rows = []
    for part, r in area.items():
        params = ", ".join(f"{k} {str(v).strip(chr(34))}" for k, v in r["parameters"].items())
        module = f"`{r['module']}`" + (f" ({params})" if params else "")
        transistors = whole(r["transistors"]) + ("+" if r["transistors_lower_bound"] else "")
        rows.append([part, module, whole(r["generic_cells"]), transistors, whole(r["osu018_um2"]),
                     whole(r["osu018_fmax_mhz"]), whole(r["sky130_hd_um2"])])
    lines = table(["part", "module", "generic cells", "transistors (est.)", "OSU018 µm²", "OSU018 Fmax est. MHz",
                   "sky130 hd µm²"], rows, ["---", "---", "---:", "---:", "---:", "---:", "---:"])
    return "\n".join(lines)


def area_summary_block(inputs: Inputs) -> str:
    area = inputs.report("area.json")
    small, fast = area[AREA_PROFILE]["sky130_hd_um2"], area[SPEED_PROFILE]["sky130_hd_um2"]
    regs = area[REGISTER_FILE]["sky130_hd_um2"]
    serial, mul, lut = (area[name] for name in SQUARERS)
    ring, bypass = area[READER_RING]["sky130_hd_um2"], area[READER_BYPASS]["sky130_hd_um2"]
    wrapped_small, wrapped_fast = area[WRAPPED["area"]]["sky130_hd_um2"], area[WRAPPED["speed"]]["sky130_hd_um2"]

    def both(a: Report, b: Report) -> str:
        return f"{ratio(a['osu018_um2'], b['osu018_um2'])} (OSU018), {ratio(a['sky130_hd_um2'], b['sky130_hd_um2'])} (sky130)"

    lines = [
        f"* Whole block, sky130_fd_sc_hd: area profile **{whole(small)} µm²**, speed profile **{whole(fast)} µm²** "
        f"({ratio(fast, small)} the area profile). Scaled ideally to {TARGET_NM} nm (× ({TARGET_NM}/{SKY130_NM})²): "
        f"{whole(scaled(small))} and {whole(scaled(fast))} µm², beside the paper's {whole(PAPER_AREA_UM2)} µm². "
        f"The register file (both trees, APB) is {whole(regs)} µm², {100 * regs / small:.0f} % of the area profile.",
        f"* Squarer alone: the table (`LUT`) is {both(lut, mul)} the multiplier (`MUL`) and {both(lut, serial)} the "
        f"shift-and-add squarer (`SERIAL`); `SERIAL` is {both(serial, mul)} the multiplier.",
        f"* SRAM front end: the wrapper adds {whole(wrapped_small - small)} µm² to the area profile and "
        f"{whole(wrapped_fast - fast)} µm² to the speed profile; at READ_LATENCY 1 the ring reader (`ISSUE_AHEAD` 1) "
        f"is {whole(ring - bypass)} µm² larger than the bypass reader (`ISSUE_AHEAD` 0).",
    ]
    return "\n".join(lines)


AREA_TEXTURE = "whole block, area profile, texture"
SPEED_TEXTURE = "whole block, speed profile, texture"
TEXTURE_AREA_TARGET = 215_000  # issue 30: the TEXTURE = 1 area profile, sky130_fd_sc_hd


def texture_choice_block(inputs: Inputs) -> str:
    """The TEXTURE default: the held-out comparison and what the texture costs."""
    d = inputs.report("texture_decision.json")
    area = inputs.report("area.json")
    small, small_t = area[AREA_PROFILE]["sky130_hd_um2"], area[AREA_TEXTURE]["sky130_hd_um2"]
    fast, fast_t = area[SPEED_PROFILE]["sky130_hd_um2"], area[SPEED_TEXTURE]["sky130_hd_um2"]
    rule = "more" if d["texture_better"] else "no more"
    lines = [
        f"* Held out by scene family ({d['families']} families, each family's mean 3-pixel error once): the paper's "
        f"four features {d['paper_family_mean']:.2f} %, the six with texture {d['texture_family_mean']:.2f} %; the "
        f"texture lowers the error by **{d['gain']:.2f} ± {d['gain_stderr']:.2f}** points (standard error of the "
        f"paired difference), {rule} than its standard error. It is better on {d['families_better']} families and "
        f"worse on {d['families_worse']}.",
        f"* Cost, sky130_fd_sc_hd: area profile {whole(small)} → **{whole(small_t)} µm²** "
        f"({100 * (small_t / small - 1):+.1f} %; the target is {whole(TEXTURE_AREA_TARGET)}), speed profile "
        f"{whole(fast)} → {whole(fast_t)} µm² ({100 * (fast_t / fast - 1):+.1f} %).",
    ]
    return "\n".join(lines)


# ------------------------------------------------------------- bench flow
def ms(clocks: float, fmax: float | None) -> str:
    return "–" if not fmax else f"{1000 * clocks / (fmax * 1e6):.3f}"


def clocks_block(inputs: Inputs) -> str:
    bench, fpga = inputs.report("bench.json"), inputs.report("fpga.json")
    fmax = fpga["fmax_mhz"]
    rows = []
    for frame, r in bench["frames"].items():
        paper = f"{r['paper_ms']:g} ms" if r["paper_ms"] else ""
        rows.append([frame, whole(r["beats"]), whole(r["clocks"]), str(r["latency"]), whole(r["bound"]),
                     ms(r["clocks"], fmax), f"{r['ms_at_1_2_ghz']:.4f}", paper])
    exact = all(r["clocks"] == r["bound"] for r in bench["frames"].values())
    lines = [f"Speed profile (ms at {mhz(fmax)} MHz, reports/fpga.json's median seed, and at 1.2 GHz):", ""]
    lines += table(["frame", "beats", "clocks, first beat to result", "latency", "bound ceil(N/21) + latency",
                    f"ms at {mhz(fmax)} MHz", "ms at 1.2 GHz", "paper"], rows,
                   ["---", "---:", "---:", "---:", "---:", "---:", "---:", "---"])
    area_rows = [[frame, whole(r["beats"]), whole(r["clocks"]), str(r["latency"]), whole(r["bound"])]
                 for frame, r in bench["area_profile_frames"].items()]
    exact = exact and all(r["clocks"] == r["bound"] for r in bench["area_profile_frames"].values())
    lines += ["", "Area profile:", ""]
    lines += table(["frame", "beats", "clocks, first beat to result", "latency", "bound ceil(N/21) + latency"], area_rows,
                   ["---", "---:", "---:", "---:", "---:"])
    sram_rows = []
    extras = set()
    for name, r in bench["sram_front_end_frames"].items():
        extras.add(r["extra_over_stream"] - r["read_latency"])
        sram_rows.append([name.split(",")[0], str(r["read_latency"]), whole(r["clocks"]), whole(r["stream_clocks_per_frame"]),
                          str(r["extra_over_stream"])])
    lines += ["", "SRAM front end (`predstereo_sram_top`, speed profile), from the clock the reader takes its start:", ""]
    lines += table(["frame", "READ_LATENCY", "clocks, start to result", "stream: first beat to result", "extra"], sram_rows,
                   ["---", "---:", "---:", "---:", "---:"])
    extra = (f"READ_LATENCY + {extras.pop()} on every row" if len(extras) == 1
             else "READ_LATENCY + " + " or ".join(str(e) for e in sorted(extras)))
    lines += ["", f"Every stream frame takes {'exactly' if exact else 'more than'} its bound; the SRAM front end's "
              f"extra is {extra}."]
    return "\n".join(lines)


def verilator_frame(bench: Report) -> str:
    speed = bench["sim_speed_clocks_per_s"]["verilator"]
    return next((f for f, r in bench["frames"].items() if r["sim_clocks_per_s"] == speed), "largest")


def sim_speed_block(inputs: Inputs) -> str:
    bench = inputs.report("bench.json")
    speed = bench["sim_speed_clocks_per_s"]
    paper = bench["frames"][KITTI_FRAME]["paper_ms"]
    return (f"Verilator {whole(speed['verilator'])} clocks/s on the {verilator_frame(bench)} frame, Icarus "
            f"{whole(speed['icarus'])} clocks/s on {ICARUS_FRAME} (wall clock of the machine that ran `make bench`, "
            f"start-up included). The golden model computes a {KITTI_FRAME} pair's features in "
            f"{bench['model_ms_per_1242x375_pair']:g} ms on one core (the paper's block: {paper:g} ms).")


# ------------------------------------------------------ verification flows
METHODS = {"prove": "k-induction", "bmc": "bounded model check", "cover": "cover", "live": "liveness"}


def proof_counts(found: list[Proof]) -> str:
    files = len({p.name.split(".")[0] for p in found})
    by_mode = {m: sum(1 for p in found if p.mode == m) for m in dict.fromkeys(p.mode for p in found)}
    kinds = ", ".join(f"{n} by {METHODS.get(m, m)}" for m, n in by_mode.items())
    return f"{len(found)} SymbiYosys proofs in {files} files ({kinds})"


def proofs_block(inputs: Inputs) -> str:
    found = inputs.proofs()
    rows = []
    for p in found:
        method = f"k-induction, depth {p.depth}" if p.mode == "prove" else f"{METHODS.get(p.mode, p.mode)}, {p.depth} steps"
        rows.append([f"`{p.name}`", method])
    return "\n".join([proof_counts(found) + ", from the tasks of `formal/*.sby`:", "", *table(["proof", "method"], rows)])


def functional_bins(cov: Report) -> str:
    counts = [n for bins in cov["functional"].values() for n in bins.values()]
    return f"{sum(1 for n in counts if n)} of {len(counts)}"


def coverage_block(inputs: Inputs) -> str:
    cov = inputs.report("coverage.json")
    holes = cov["functional_holes"]
    lines = [f"**Whole block: line {pct(cov['line_pct'])} % ({whole(cov['line_hit'])} of {whole(cov['line_points'])}), "
             f"toggle {pct(cov['toggle_pct'])} % ({whole(cov['toggle_hit'])} of {whole(cov['toggle_points'])}).** "
             f"Functional bins of the top bench: {functional_bins(cov)} hit"
             + (f"; never hit: {', '.join(holes)}." if holes else "."), ""]
    rows = [[f"`{m}`", pct(r["line_pct"]), whole(r["line_points"]), pct(r["toggle_pct"]), whole(r["toggle_points"])]
            for m, r in cov["modules"].items()]
    lines += table(["module", "line %", "line points", "toggle %", "toggle points"], rows,
                   ["---", "---:", "---:", "---:", "---:"])
    return "\n".join(lines)


def killer(mutant: Report) -> str:
    """survived, proof, or bench (every other killer: the benches and pytest's tests)."""
    if not mutant["killed"]:
        return "survived"
    return "proof" if str(mutant["killed_by"] or "").startswith("proof") else "bench"


def mutation_block(inputs: Inputs) -> str:
    mut = inputs.report("mutation.json")
    per_file: dict[str, dict[str, int]] = {}
    for m in mut["mutants"]:
        counts = per_file.setdefault(m["file"], {"mutants": 0, "bench": 0, "proof": 0, "survived": 0})
        counts["mutants"] += 1
        counts[killer(m)] += 1
    bench = sum(c["bench"] for c in per_file.values())
    proof = sum(c["proof"] for c in per_file.values())
    survivors = mut["survivors"]
    lines = [f"**{mut['killed']} of {mut['total']} mutants killed** ({bench} by a bench, {proof} by a proof); "
             + (f"survivors: {', '.join(f'`{s}`' for s in survivors)}." if survivors else "no survivor."), ""]
    rows = [[f"`{f}`", str(c["mutants"]), str(c["bench"]), str(c["proof"]), str(c["survived"])] for f, c in per_file.items()]
    lines += table(["RTL file", "mutants", "killed by a bench", "killed by a proof", "survived"], rows,
                   ["---", "---:", "---:", "---:", "---:"])
    return "\n".join(lines)


# ------------------------------------------------------------------ README
def readme_block(inputs: Inputs) -> str:
    area, fpga, bench = inputs.report("area.json"), inputs.report("fpga.json"), inputs.report("bench.json")
    cov, mut = inputs.report("coverage.json"), inputs.report("mutation.json")
    builds = fpga["builds"]
    speed = builds[fpga["fmax_build"]]
    hit, total = met(speed, fpga["target_mhz"])
    small, fast = area[AREA_PROFILE]["sky130_hd_um2"], area[SPEED_PROFILE]["sky130_hd_um2"]
    serial, mul, lut = (area[name] for name in SQUARERS)
    lut_mul = sorted(lut[k] / mul[k] for k in ("osu018_um2", "sky130_hd_um2"))
    lut_serial = sorted(lut[k] / serial[k] for k in ("osu018_um2", "sky130_hd_um2"))
    kitti, largest = bench["frames"][KITTI_FRAME], list(bench["frames"].items())[-1]
    exact = all(r["clocks"] == r["bound"] for r in bench["frames"].values())
    named = [(README_BUILDS[n], b) for n, b in builds.items() if n in README_BUILDS]
    noted: dict[str, list[str]] = {}
    for label, b in named:
        if b.get("note"):
            noted.setdefault(b["note"], []).append(label)
    others = ", ".join(f"{label} {mhz(b['median_fmax_mhz'])}" for label, b in named) + " MHz" + "".join(
        f" ({' and '.join(labels)} {note})" for note, labels in noted.items())
    rows = [
        ["area, whole block (SERIAL squarer)",
         f"area profile {whole(small)} µm² sky130_fd_sc_hd, ≈ {whole(scaled(small))} µm² scaled to {TARGET_NM} nm "
         f"(paper: {whole(PAPER_AREA_UM2)} µm²); speed profile {whole(fast)} µm²"],
        ["squarer choice", f"the paper's 65536x16 table costs {lut_mul[0]:.1f}–{lut_mul[1]:.1f}x a multiplier as logic and "
         f"{lut_serial[0]:.0f}–{lut_serial[1]:.0f}x the shift-and-add squarer: `SERIAL` is the default, `MUL` and `LUT` stay "
         "verified"],
        ["Fmax, ECP5-85F", f"speed profile, grade {speed['speed_grade']}, {total} seeds: "
         f"{' / '.join(mhz(v) for v in seeds(speed))} MHz, median {mhz(fpga['fmax_mhz'])}, worst {mhz(fpga['min_fmax_mhz'])} "
         f"(target {fpga['target_mhz']} on every seed: {'met' if hit == total else f'not met, {hit} of {total}'}); grade "
         f"{builds[GRADE8_BUILD]['speed_grade']}: {' / '.join(mhz(v) for v in seeds(builds[GRADE8_BUILD]))}; medians at grade 6: "
         f"{others}"],
        ["SRAM front end, ECP5", f"reader alone {' / '.join(mhz(v) for v in seeds(builds[SRAM_READER_BUILD]))} MHz, "
         f"`predstereo_sram_top` (speed profile) {' / '.join(mhz(v) for v in seeds(builds[SRAM_BUILD]))} MHz"],
        ["clocks per frame", f"{KITTI_FRAME}: {whole(kitti['beats'])} beats, {whole(kitti['clocks'])} clocks first beat "
         f"to result; {largest[0]}: {whole(largest[1]['beats'])} beats, {whole(largest[1]['clocks'])} clocks"
         + (" (every bench frame takes exactly the bound ceil(N/21) + latency)" if exact else "")],
        ["latency, last beat to `result_valid`", f"{kitti['latency']} clocks in the speed profile, "
         f"{bench['area_profile_frames'][KITTI_FRAME]['latency']} in the area profile (`make bench`, every frame size)"],
        ["formal, end to end", f"one result per frame, in order, within {latency_bound('SPEED')} clocks (speed) and "
         f"{latency_bound('AREA')} (area) of its last beat, from any state (SPEC: {SPEC_LATENCY})"],
        ["SRAM front end, clocks", sram_extra(bench)],
        ["simulation speed", f"Verilator {whole(bench['sim_speed_clocks_per_s']['verilator'])} clocks/s, Icarus "
         f"{whole(bench['sim_speed_clocks_per_s']['icarus'])} clocks/s (`make bench`)"],
        ["formal", proof_counts(inputs.proofs())],
        ["coverage", f"line {pct(cov['line_pct'])} %, toggle {pct(cov['toggle_pct'])} % of the block and its SRAM front "
         f"end under the fast Verilator regression; {functional_bins(cov)} functional bins hit"],
        ["mutation", f"{mut['killed']} of {mut['total']} single-point RTL mutants killed"],
        ["gate-level", gate_level(inputs.report("gls.json"))],
    ]
    return "\n".join(table(["measured (reports/)", ""], rows))


def sram_extra(bench: Report) -> str:
    """Start to result against the stream's clocks, per read latency (the same on every frame size, or each shown)."""
    extra: dict[int, set[int]] = {}
    for row in bench["sram_front_end_frames"].values():
        extra.setdefault(row["read_latency"], set()).add(row["extra_over_stream"])
    return ("start to result = the stream's clocks + " + ", ".join(
        f"{'/'.join(str(e) for e in sorted(v))} at READ_LATENCY {r}" for r, v in sorted(extra.items()))
        + " (speed profile, every frame size of `make bench`)")


def gate_level(gls: Report) -> str:
    runs = gls["simulators"]
    passed = all(r["passed"] for r in runs.values())
    each = "; ".join(f"{sim} {r['seconds']:,} s" for sim, r in runs.items())
    first = next(iter(runs.values()))
    return (f"{whole(gls['netlist']['cells'])} Yosys generic cells, {whole(gls['netlist']['flops'])} flip-flops; the top "
            f"regression {'passes' if passed else 'FAILS'} on the netlist on {' and '.join(runs)} ({first['frames']} frames, "
            f"{whole(first['clocks'])} clocks; {each}; worst latency {first['max_latency']} clocks) (`make gls`)")


# ------------------------------------------------------------------ blocks
@dataclass(frozen=True)
class Block:
    name: str
    doc: str       # the file, relative to ROOT
    source: str    # what the marker says it is generated from
    make: Callable[[Inputs], str]

    @property
    def markers(self) -> tuple[str, str]:
        return (f"<!-- BEGIN {self.name}: generated from {self.source} ({PROG}); do not edit -->",
                f"<!-- END {self.name} -->")


BLOCKS = (
    Block("timing fpga", "docs/TIMING.md", "reports/fpga.json", timing_block),
    Block("timing sram", "docs/TIMING.md", "reports/fpga.json", timing_sram_block),
    Block("timing texture", "docs/TIMING.md", "reports/fpga.json", timing_texture_block),
    Block("area", "docs/PERFORMANCE.md", "reports/area.json", area_block),
    Block("area summary", "docs/PERFORMANCE.md", "reports/area.json", area_summary_block),
    Block("fpga", "docs/PERFORMANCE.md", "reports/fpga.json", fpga_block),
    Block("clocks per frame", "docs/PERFORMANCE.md", "reports/bench.json and reports/fpga.json", clocks_block),
    Block("simulation speed", "docs/PERFORMANCE.md", "reports/bench.json", sim_speed_block),
    Block("proofs", "docs/VERIFICATION.md", "formal/*.sby", proofs_block),
    Block("coverage", "docs/VERIFICATION.md", "reports/coverage.json", coverage_block),
    Block("mutation", "docs/VERIFICATION.md", "reports/mutation.json", mutation_block),
    Block("numbers", "README.md", "reports/*.json and formal/*.sby", readme_block),
    Block("texture choice", "docs/ARCHITECTURE.md", "reports/texture_decision.json and reports/area.json", texture_choice_block),
)


def regenerate(root: Path) -> tuple[dict[str, tuple[str, str]], list[tuple[str, str]]]:
    """Each doc's text now and as the reports make it, and the (doc, block) pairs that differ."""
    inputs = Inputs(root)
    texts: dict[str, tuple[str, str]] = {}
    stale: list[tuple[str, str]] = []
    for block in BLOCKS:
        path = root / block.doc
        if block.doc not in texts:
            if not path.is_file():
                raise InputError(f"{block.doc}: missing")
            texts[block.doc] = (path.read_text(),) * 2
        old, new = texts[block.doc]
        try:
            made = block.make(inputs)
        except InputError:
            raise
        except (TypeError, ValueError, LookupError, AttributeError, ZeroDivisionError) as error:
            raise InputError(f"{block.source}: a value the {block.name!r} block needs is missing or not a number "
                             f"({error})") from None
        try:
            spliced = splice(new, block.markers, made, Path(block.doc))
        except InputError:
            raise InputError(f"{block.doc}: the markers of the {block.name!r} block are missing") from None
        if spliced != new:
            stale.append((block.doc, block.name))
        texts[block.doc] = (old, spliced)
    return texts, stale


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n")[0])
    parser.add_argument("--check", action="store_true", help="exit 1 naming each stale file and block; write nothing")
    args = parser.parse_args(argv)
    try:
        texts, stale = regenerate(ROOT)
    except InputError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    if args.check:
        for doc, name in stale:
            print(f"{doc}: the {name!r} block is out of date ({PROG})", file=sys.stderr)
        return 1 if stale else 0
    for doc, (old, new) in texts.items():
        if new != old:
            (ROOT / doc).write_text(new)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
