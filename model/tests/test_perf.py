# SPDX-License-Identifier: Apache-2.0
"""The synthesis flow: the sky130 area-only liberty against the library's own models, and a report on a small module."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest
from predstereo.builds import reader_first_beat, reader_issue_ahead
from predstereo.errors import InputError
from predstereo.paths import REPO_ROOT
from predstereo.perf.only import only_names
from predstereo.toolcheck import missing_area_tools, missing_icarus, missing_synth

if missing_synth() is not None:
    pytest.skip(str(missing_synth()), allow_module_level=True)

from predstereo.perf.sky130_liberty import COMBINATIONAL, PREFIX, cells_folder, inputs_of, lef_of, lef_size


def liberty_value(function: str, values: dict[str, int]) -> int:
    expr = function.replace("!", " not ").replace("&", " and ").replace("|", " or ").replace("^", " != ")
    expr = re.sub(r"[A-Z][A-Z0-9]*", lambda m: str(bool(values[m.group(0)])), expr)
    return int(eval(expr))  # the function strings are this module's own constants


@pytest.mark.skipif(missing_icarus() is not None, reason=str(missing_icarus()))
def test_liberty_functions_match_the_cells_own_verilog(tmp_path: Path) -> None:
    for cell, (output, function) in COMBINATIONAL.items():
        model = cells_folder() / cell.rsplit("_", 1)[0] / f"{PREFIX}{cell}.functional.v"
        pins = inputs_of(function)
        bench = tmp_path / f"{cell}.v"
        ports = ", ".join(f".{p}(in[{i}])" for i, p in enumerate(pins))
        bench.write_text(f"module tb; reg [{len(pins) - 1}:0] in; wire out; integer i;\n"
                         f"{PREFIX}{cell} dut(.{output}(out), {ports});\n"
                         f"initial begin for (i = 0; i < {2 ** len(pins)}; i = i + 1) begin\n"
                         "  in = i; #1 $display(\"%0d %b\", i, out);\nend end\n"
                         "endmodule\n")
        done = subprocess.run(["iverilog", "-o", str(tmp_path / "a.out"), str(bench), str(model)], capture_output=True, text=True)
        assert done.returncode == 0, done.stderr
        sim = subprocess.run(["vvp", str(tmp_path / "a.out")], capture_output=True, text=True).stdout.split("\n")
        rows = [line for line in sim if line.strip()]
        assert len(rows) == 2 ** len(pins)
        for line in rows:
            index, value = line.split()
            values = {p: (int(index) >> i) & 1 for i, p in enumerate(pins)}
            assert int(value) == liberty_value(function, values), f"{cell} at {values}"
        width, height, _ = lef_size(lef_of(cell))
        assert 1.0 < width * height < 40.0


@pytest.mark.skipif(missing_area_tools() is not None, reason=str(missing_area_tools()))
def test_area_report_on_a_small_module(tmp_path: Path) -> None:
    from predstereo.perf.area import run

    results = run(tmp_path, include_table=False, modules={"divider": ("predstereo_divider", {"DIVISOR_WIDTH": 8, "QUOTIENT_WIDTH": 4})},
                  work=tmp_path / "synth")
    parsed = json.loads((tmp_path / "area.json").read_text())["divider"]
    assert parsed == results["divider"]
    assert parsed["generic_cells"] > 10 and parsed["transistors"] > 100
    assert 100 < parsed["osu018_um2"] and 10 < parsed["sky130_hd_um2"] < parsed["osu018_um2"]
    assert "| divider |" in (tmp_path / "area.md").read_text()


def test_fpga_report_on_a_small_module(tmp_path: Path) -> None:
    from predstereo.perf.fpga import run

    result = run(tmp_path, builds={"small": {"DIVISOR_WIDTH": 8, "QUOTIENT_WIDTH": 4}}, seeds=(1,), top="predstereo_divider",
                 work=tmp_path / "synth", grades={"small, grade 8": ("small", 8)})
    parsed = json.loads((tmp_path / "fpga.json").read_text())
    assert parsed["fmax_mhz"] == result["fmax_mhz"] and parsed["fmax_mhz"] > 50
    assert parsed["builds"]["small"]["resources"]["FF"] > 10
    fast = parsed["builds"]["small, grade 8"]
    assert fast["speed_grade"] == 8 and parsed["builds"]["small"]["speed_grade"] == 6
    assert fast["resources"] == parsed["builds"]["small"]["resources"], "a speed grade changes timing, not the netlist"
    for build in parsed["builds"].values():
        run_ = build["runs"][0]
        # Two timing engines on one routed design: nextpnr's own analysis and
        # the longest-path pass over its SDF must name the same worst path.
        assert abs(1000.0 / run_["sdf_worst_ns"] - run_["fmax_mhz"]) < 0.2, run_
        assert run_["near_critical"] == [] or run_["near_critical"][0]["worst_ns"] == run_["sdf_worst_ns"]


def test_sdf_timing_by_hand(tmp_path: Path) -> None:
    """A two-flop SDF whose longest path is known: 100 + 300 + 200 + 50 ps."""
    from predstereo.perf.sdf_timing import analyse

    sdf = tmp_path / "tiny.sdf"
    sdf.write_text("""(DELAYFILE (SDFVERSION "3.0") (DIVIDER /) (TIMESCALE 1ps)
  (CELL (CELLTYPE "top") (INSTANCE )
    (DELAY (ABSOLUTE
      (INTERCONNECT a_q/Q lut/A (10:20:300) (10:20:300))
      (INTERCONNECT a_q/Q lut/B (10:20:30) (10:20:30))
      (INTERCONNECT lut/F b_q/DI (0:0:0) (0:0:0)))))
  (CELL (CELLTYPE "TRELLIS_FF") (INSTANCE a_q) (DELAY (ABSOLUTE (IOPATH CLK Q (90:95:100) (90:95:100)))))
  (CELL (CELLTYPE "TRELLIS_COMB") (INSTANCE lut)
    (DELAY (ABSOLUTE (IOPATH A F (150:175:200) (150:175:200)) (IOPATH B F (1:1:1) (1:1:1)))))
  (CELL (CELLTYPE "TRELLIS_FF") (INSTANCE b_q) (DELAY (ABSOLUTE (IOPATH CLK Q (90:95:100) (90:95:100))))
    (TIMINGCHECK (SETUPHOLD (posedge DI) (posedge CLK) (50:50:50) (0:0:0)))))
""")
    summary = analyse(sdf, period_ns=0.7)
    assert summary.worst_ns == 0.65 and summary.endpoints == 1
    assert [(g.source, g.destination, g.endpoints) for g in summary.groups] == [("a_q", "b_q", 1)]
    (tmp_path / "cut.sdf").write_text(sdf.read_text()[:200])
    with pytest.raises(InputError):
        analyse(tmp_path / "cut.sdf", period_ns=1.0)


def test_bench_clocks_match_the_bound(tmp_path: Path) -> None:
    from predstereo.perf.clocks_per_frame import frame_clocks

    row = frame_clocks(64, 48, "verilator")
    assert row["beats"] == -(-64 * 48 // 21) == row["stream_clocks"], "one beat per clock"
    assert row["clocks"] == row["bound"] and 0 < row["latency"] <= 512


def test_bench_clocks_through_the_sram_front_end() -> None:
    """make bench's SRAM rows: the frame's clocks from the reader's start are the stream's from the first
    beat plus the reader's start to first beat (the goal is at most READ_LATENCY + 2)."""
    from predstereo.perf.clocks_per_frame import frame_clocks

    stream = frame_clocks(64, 48, "verilator")
    latency = 2  # the build test_cli's SRAM run makes too
    row = frame_clocks(64, 48, "verilator", "SPEED", "sram", latency)
    assert row["latency"] == stream["latency"] and row["clocks_from_first_beat"] == stream["clocks"]
    assert row["clocks"] == stream["clocks"] + reader_first_beat(latency, reader_issue_ahead("SPEED")) <= stream["clocks"] + latency + 2


@pytest.mark.parametrize(("module", "what"), [("predstereo.perf.fpga", "builds"), ("predstereo.perf.area", "area rows")])
def test_an_unknown_only_name_is_one_line_before_any_work(module: str, what: str) -> None:
    done = subprocess.run([sys.executable, "-m", module, "--only=no such job"], capture_output=True, text=True,
                          cwd=REPO_ROOT, timeout=60)
    assert done.returncode == 2 and "Traceback" not in done.stderr
    assert done.stderr.startswith(f"error: unknown {what} ['no such job']; known: [")
    assert len(done.stderr.strip().splitlines()) == 1


def test_only_names_keeps_the_order_given() -> None:
    assert only_names("b;a;", ["a", "b"], "jobs") == ["b", "a"]
    assert only_names(None, ["a"], "jobs") == []
    with pytest.raises(InputError, match=r"unknown jobs \['c'\]"):
        only_names("a;c", ["a", "b"], "jobs")
