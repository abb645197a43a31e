# SPDX-License-Identifier: Apache-2.0
"""`make mutation`: single-point mutants of the RTL, each of which the regression
or a proof must catch.

    python -m predstereo.verify.mutation [--list] [NAME ...]

Each mutant changes one place in one RTL file (an operator, a compare, a
mask bit, a reset term, a constant) in a copy of rtl/. The benches that
exercise that file run on the copy with Verilator (stopping at the first
failure); if every one passes, the proofs that read the file run on it. A
mutant neither catches is a survivor: a missing test. The kill rate goes to
reports/mutation.md and reports/mutation.json.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import signal
import subprocess
import sys
import time
import tomllib
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from pathlib import Path

from tqdm import tqdm

from ..errors import InputError
from ..paths import BUILD_DIR, REPO_ROOT, RTL_DIR, RTL_DIR_ENV

WORK_DIR = BUILD_DIR / "mutation"
BENCH_TIMEOUT_S = 900
REPORT_DIR = REPO_ROOT / "reports"

TOP = "tb/top/test_top.py::test_top[verilator]"
TOP_OVERFLOW = "tb/top/test_top.py::test_top_overflow"  # slow: run only for a mutant the others miss
DATAPATH = "tb/datapath/test_datapath.py::test_datapath[verilator-SERIAL]"
DATAPATH_LUT = "tb/datapath/test_datapath.py::test_datapath[verilator-LUT]"
TOP_AREA = "tb/top/test_top.py::test_top_area_profile[verilator]"
DATAPATH_AREA = "tb/datapath/test_datapath.py::test_datapath_area_profile[verilator]"
OVERFLOW_AREA = "tb/datapath/test_datapath.py::test_datapath_area_overflow[verilator]"
OVERFLOW = "tb/datapath/test_datapath.py::test_datapath_overflow[verilator]"
# TEXTURE = 1 (SPEC section 8).
DATAPATH_TEXTURE = "tb/datapath/test_datapath.py::test_datapath_texture[verilator-SPEED]"
DATAPATH_TEXTURE_AREA = "tb/datapath/test_datapath.py::test_datapath_texture[verilator-AREA]"
OVERFLOW_TEXTURE = "tb/datapath/test_datapath.py::test_datapath_texture_overflow[verilator-SPEED]"
TOP_TEXTURE = "tb/top/test_top.py::test_top_texture[verilator-SPEED]"
TOP_TEXTURE_AREA = "tb/top/test_top.py::test_top_texture[verilator-AREA]"
# test_sram_reader[READ_LATENCY-ISSUE_AHEAD-simulator]
READER_1 = "tb/sram_reader/test_sram_reader.py::test_sram_reader[1-1-verilator]"
READER_2 = "tb/sram_reader/test_sram_reader.py::test_sram_reader[2-1-verilator]"
READER_1_DIRECT = "tb/sram_reader/test_sram_reader.py::test_sram_reader[1-0-verilator]"
READER_2_DIRECT = "tb/sram_reader/test_sram_reader.py::test_sram_reader[2-0-verilator]"
TOP_SRAM = "tb/top/test_top.py::test_top_sram[verilator-1-SPEED]"
FIFO = tuple(f"tb/line_fifo/test_line_fifo.py::test_line_fifo[{form}-1025-verilator]"
             for form in ("REGISTERED-3", "BYPASS-1", "REGISTERED-4", "BYPASS-2", "REGISTERED-2"))
FIFO_PROOFS = ("line_fifo.registered3", "line_fifo.bypass1", "line_fifo.registered4", "line_fifo.bypass2",
               "line_fifo.registered2")
READER_PROOFS = ("sram_reader.latency1", "sram_reader.latency2", "sram_reader.latency1_direct", "sram_reader.latency2_direct")
TOP_RESET = "tb/top_reset/test_top_reset.py::test_top_reset[verilator-speed-stream-rst]"
# test_frame_acc[PIXEL_WIDTH-CLEARING-SUMS_LATENCY-simulator]
ACCUMULATORS = ((*(f"tb/frame_acc/test_frame_acc.py::test_frame_acc[10-{form}-verilator]"
                   for form in ("0-1", "0-0", "1-0", "1-1", "0-5")), DATAPATH, OVERFLOW, DATAPATH_AREA, OVERFLOW_AREA,
                 DATAPATH_TEXTURE, OVERFLOW_TEXTURE, DATAPATH_TEXTURE_AREA),
                ("frame_acc_reset.staged", "frame_acc_reset.staged_late", "frame_acc_reset.staged_later",
                 "frame_acc_reset.clearing",
                 "frame_acc_reset.clearing_late", "top_latency.area", "top_latency.speed"))
# The benches and proofs that read each RTL file, cheapest first.
CHECKS: dict[str, tuple[tuple[str, ...], tuple[str, ...]]] = {
    "predstereo_dark_detect.v": (("tb/dark_detect/test_dark_detect.py::test_dark_detect[verilator]",), ("dark_detect",)),
    "predstereo_adder_tree.v": (("tb/adder_tree",), ("adder_tree.channel_default", "adder_tree.popcount_default")),
    "predstereo_line_decode.v": (("tb/line_decode/test_line_decode.py::test_line_decode[verilator]", DATAPATH, DATAPATH_AREA), ()),
    "predstereo_line_stats.v": ((DATAPATH,), ()),
    "predstereo_line_texture.v": ((DATAPATH_TEXTURE, DATAPATH_TEXTURE_AREA), ("line_texture.area", "line_texture.speed")),
    "predstereo_squarer.v": (("tb/squarer",), ("squarer.mul", "squarer.control")),
    "predstereo_divider.v": (("tb/divider",), ("divider.free_d4q4", "divider.control")),
    "predstereo_weight.v": (("tb/weight/test_weight.py::test_weight[verilator]", DATAPATH), ()),
    **{name: ACCUMULATORS for name in ("predstereo_frame_acc.v", "predstereo_frame_count.v", "predstereo_frame_sums.v",
                                       "predstereo_frame_handover.v")},
    "predstereo_finaliser.v": (("tb/finaliser/test_finaliser.py::test_finaliser[SERIAL-verilator]",
                                "tb/finaliser/test_finaliser.py::test_finaliser_texture[verilator-SERIAL]", DATAPATH,
                                DATAPATH_TEXTURE), ("finaliser.serial", "finaliser.texture")),
    "predstereo_datapath.v": ((DATAPATH, DATAPATH_LUT, DATAPATH_AREA, DATAPATH_TEXTURE, DATAPATH_TEXTURE_AREA, TOP),
                              ("top_latency.area", "top_latency.speed")),
    "predstereo_line_interface.v": ((DATAPATH, DATAPATH_LUT, DATAPATH_AREA, TOP), ("top_latency.area", "top_latency.speed")),
    "predstereo_tree.v": (("tb/tree/test_tree.py::test_tree[verilator]", "tb/tree/test_tree.py::test_tree_texture_slots", TOP,
                           TOP_TEXTURE), ("tree",)),
    "predstereo_predictor.v": (("tb/predictor/test_predictor.py::test_predictor[PARALLEL-verilator]",
                                "tb/predictor/test_predictor.py::test_predictor[WALK-verilator]", TOP, TOP_AREA),
                               ("predictor.parallel", "predictor.walk")),
    "predstereo_tree_walk.v": (("tb/tree_walk/test_tree_walk.py::test_tree_walk[verilator]",
                                "tb/tree_walk/test_tree_walk.py::test_tree_walk_texture_slots", TOP_AREA, TOP_TEXTURE_AREA), ()),
    "predstereo_regs.v": (("tb/regs/test_regs.py::test_regs[verilator-0]", "tb/regs/test_regs.py::test_regs[verilator-1]", TOP,
                           TOP_TEXTURE), ("top_protocol",)),
    "predstereo_top.v": ((TOP, TOP_OVERFLOW, TOP_RESET), ("top_protocol", "top_latency.area", "top_latency.speed")),
    "predstereo_sram_reader.v": ((READER_1, READER_2, READER_1_DIRECT, READER_2_DIRECT, TOP_SRAM), READER_PROOFS),
    "predstereo_line_fifo.v": ((*FIFO, READER_1, READER_2, READER_1_DIRECT, READER_2_DIRECT, TOP_SRAM),
                               FIFO_PROOFS + READER_PROOFS),
    "predstereo_pick.v": ((*FIFO[:2], READER_1, READER_1_DIRECT, TOP_SRAM),
                          ("line_fifo.registered3", "line_fifo.bypass1", "sram_reader.latency1", "sram_reader.latency1_direct")),
    "predstereo_sram_regs.v": ((TOP_SRAM,), ()),
    "predstereo_sram_top.v": ((TOP_SRAM,), ()),
}


@dataclass(frozen=True)
class Mutant:
    name: str
    file: str  # in rtl/
    old: str  # unique in the file
    new: str
    fault: str  # what a designer could have got wrong


# The table itself is data: one [[mutant]] entry each, in the order they run and are reported.
MUTANT_TABLE = Path(__file__).with_name("mutants.toml")


def mutants(table: Path = MUTANT_TABLE) -> list[Mutant]:
    """The mutant table; a malformed entry or a file that has no benches is a one-line error."""
    try:
        entries = tomllib.loads(table.read_text()).get("mutant", [])
        found = [Mutant(**entry) for entry in entries]
    except (tomllib.TOMLDecodeError, TypeError) as error:
        raise InputError(f"{table}: not a mutant table ({error})") from None
    names = [m.name for m in found]
    doubles = sorted({n for n in names if names.count(n) > 1})
    if doubles:
        raise InputError(f"{table}: mutant names used twice: {', '.join(doubles)}")
    unchecked = sorted({m.file for m in found} - set(CHECKS))
    if unchecked:
        raise InputError(f"{table}: no benches or proofs listed for {', '.join(unchecked)} (CHECKS)")
    return found


def apply(mutant: Mutant, folder: Path) -> Path:
    """A copy of rtl/ in FOLDER/rtl with the mutant applied; raises when its text is not there exactly once."""
    text = (RTL_DIR / mutant.file).read_text()
    if text.count(mutant.old) != 1:
        raise InputError(f"mutant {mutant.name}: its text occurs {text.count(mutant.old)} times in {mutant.file}, not once")
    rtl = folder / "rtl"
    if rtl.exists():
        shutil.rmtree(rtl)
    shutil.copytree(RTL_DIR, rtl)
    (rtl / mutant.file).write_text(text.replace(mutant.old, mutant.new))
    return rtl


@dataclass
class Verdict:
    name: str
    file: str
    fault: str
    killed: bool
    killed_by: str
    seconds: float


def run_benches(rtl: Path, benches: Sequence[str], log: Path) -> str | None:
    """The first bench that fails on the mutant, or None."""
    env = dict(os.environ, **{RTL_DIR_ENV: str(rtl)})
    for bench in benches:
        # A folder runs its Verilator tests; a test id runs as it is (slow ones included).
        selector = [] if "::" in bench else ["-k", "verilator"]
        command = [sys.executable, "-m", "pytest", "-x", "-q", "-p", "no:cacheprovider", *selector, bench]
        # Its own session, so that a hang is killed with the simulator pytest started, not pytest alone
        # (an orphaned simulator would run on and take a core from every run after it).
        with subprocess.Popen(command, cwd=REPO_ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                              start_new_session=True) as process:
            try:
                stdout, stderr = process.communicate(timeout=BENCH_TIMEOUT_S)
            except subprocess.TimeoutExpired:
                # The benches' own simulated-time limits fail a hang well before this.
                os.killpg(process.pid, signal.SIGKILL)
                process.communicate()
                with log.open("a") as out:
                    out.write(f"==== {bench}: no verdict in {BENCH_TIMEOUT_S} s\n")
                return f"{bench} (hung)"
            except BaseException:  # Ctrl-C or a kill of this run: take the bench's session with it
                os.killpg(process.pid, signal.SIGKILL)
                raise
        done = subprocess.CompletedProcess(command, process.returncode, stdout, stderr)
        with log.open("a") as out:
            out.write(f"==== {bench}: exit {done.returncode}\n{done.stdout[-6000:]}\n{done.stderr[-3000:]}\n")
        if done.returncode not in (0, 5):  # 5: nothing collected (not a kill)
            return bench
    return None


def run_proofs(mutant: Mutant, rtl: Path, proofs: Sequence[str], folder: Path) -> str | None:
    from . import formal

    if not proofs or formal.missing_tools() is not None:
        return None
    for proof in formal.select(list(proofs), quick=False):
        config = formal.mutated_config(proof.sby, f"rtl/{mutant.file}", rtl / mutant.file, folder / "formal")
        outcome = formal.run_sby(config, proof.task, folder / "formal" / proof.name.replace(".", "_"), proof.name)
        if outcome.status != "PASS":
            return f"proof {proof.name} ({outcome.status})"
    return None


def judge(mutant: Mutant) -> Verdict:
    folder = WORK_DIR / mutant.name
    folder.mkdir(parents=True, exist_ok=True)
    log = folder / "log.txt"
    log.write_text(f"{mutant.file}: {mutant.old!r} -> {mutant.new!r}\n")
    begin = time.monotonic()
    rtl = apply(mutant, folder)
    benches, proofs = CHECKS[mutant.file]
    caught = run_benches(rtl, benches, log)
    caught = f"bench {caught}" if caught else run_proofs(mutant, rtl, proofs, folder)
    return Verdict(mutant.name, mutant.file, mutant.fault, caught is not None, caught or "", round(time.monotonic() - begin, 1))


def with_earlier(verdicts: Sequence[Verdict]) -> list[Verdict]:
    """Verdicts of a partial run merged into the last report's (for mutants still in the table), in table order."""
    report = REPORT_DIR / "mutation.json"
    table = mutants()
    known = {m.name for m in table}
    by_name = {}
    if report.exists():
        by_name = {v["name"]: Verdict(**v) for v in json.loads(report.read_text()).get("mutants", []) if v["name"] in known}
    by_name.update({v.name: v for v in verdicts})
    return [by_name[m.name] for m in table if m.name in by_name]


def write_reports(verdicts: Sequence[Verdict]) -> None:
    killed = sum(v.killed for v in verdicts)
    REPORT_DIR.mkdir(exist_ok=True)
    data = {
        "total": len(verdicts),
        "killed": killed,
        "survivors": [v.name for v in verdicts if not v.killed],
        "mutants": [asdict(v) for v in verdicts],
    }
    (REPORT_DIR / "mutation.json").write_text(json.dumps(data, indent=2) + "\n")
    lines = [
        "# Mutation check",
        "",
        "Generated by `make mutation` (model/predstereo/verify/mutation.py): one single-point change of the RTL",
        "per mutant, run through the Verilator benches that read the file, then the proofs that read it.",
        "",
        f"**{killed} of {len(verdicts)} killed** ({100.0 * killed / max(1, len(verdicts)):.0f} %).",
        "",
        "| mutant | file | fault | caught by | seconds |",
        "|---|---|---|---|---|",
    ]
    lines += [f"| {v.name} | {v.file} | {v.fault} | {v.killed_by or '**survived**'} | {v.seconds:.0f} |" for v in verdicts]
    (REPORT_DIR / "mutation.md").write_text("\n".join(lines) + "\n")


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m predstereo.verify.mutation", description="Single-point RTL mutants against the regression and the proofs."
    )
    parser.add_argument("names", nargs="*", help="mutants to run (all by default)")
    parser.add_argument("--list", action="store_true", help="list the mutants")
    args = parser.parse_args(sys.argv[1:] if argv is None else argv)
    try:
        chosen = [m for m in mutants() if not args.names or m.name in args.names]
        unknown = set(args.names) - {m.name for m in chosen}
        if unknown:
            raise InputError(f"no such mutant: {', '.join(sorted(unknown))} (see --list)")
        if args.list:
            for m in chosen:
                print(f"{m.name:26} {m.file:28} {m.fault}")
            return 0
        verdicts = []
        for mutant in tqdm(chosen, desc="mutants", unit="mutant"):
            verdict = judge(mutant)
            tqdm.write(f"{mutant.name}: {'killed by ' + verdict.killed_by if verdict.killed else 'SURVIVED'} ({verdict.seconds:.0f} s)")
            verdicts.append(verdict)
    except InputError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    write_reports(with_earlier(verdicts))
    killed = sum(v.killed for v in verdicts)
    print(f"{killed} of {len(verdicts)} mutants killed")
    return 0 if killed == len(verdicts) else 1


if __name__ == "__main__":
    raise SystemExit(main())
