# SPDX-License-Identifier: Apache-2.0
"""`make bench`: clocks per frame of predstereo_top (and of predstereo_sram_top, through its SRAM) from Verilator
simulation, and simulation and model speed.

Writes reports/bench.json, reports/bench.md and reports/bench.png (the shape
of the paper's Fig. 4). Clock counts do not drift with machine load; the
wall-clock figures (simulation speed, model milliseconds) are the median of
a few runs and are reported as such.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time
from pathlib import Path

import numpy as np

from ..errors import InputError
from ..features import pair_features
from ..paths import INIT_DIR, REPO_ROOT, TEXTURE_INIT_DIR
from ..runners.top import simulate
from ..stream import pack_pair

SIZES = ((320, 240), (640, 480), (1242, 375), (1920, 1080), (2360, 1992), (3840, 2160))
PAPER_MS = {"1242x375": 10.0, "2360x1992": 24.0}
PAPER_CLOCK_HZ = 1.2e9


def random_pair(width: int, height: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    left, right = (rng.integers(0, 256, (height, width, 3), dtype=np.uint8) for _ in range(2))
    return left, right


# Through the SRAM front end: every size at read latency 1, three at read latency 2 (the
# clocks differ by one a frame; the Python SRAM model makes these the slowest runs).
SRAM_RUNS = {1: SIZES, 2: ((320, 240), (1242, 375), (1920, 1080))}
# TEXTURE = 1 (SPEC section 8): both profiles, the sizes up to KITTI's and one larger.
TEXTURE_SIZES = ((320, 240), (1242, 375), (1920, 1080))


def frame_clocks(width: int, height: int, sim: str, profile: str = "SPEED", front: str = "stream",
                 read_latency: int = 1, texture: int = 0) -> dict:
    """One frame's clocks. Stream: first beat to result. SRAM front end: from the clock the reader takes
    its start to the result (`clocks`), beside the first-beat count (`clocks_from_first_beat`)."""
    left, right = random_pair(width, height, width * height)
    stream = pack_pair(left, right)
    started = time.monotonic()
    report = simulate(stream.beats, stream.last, TEXTURE_INIT_DIR if texture else INIT_DIR, sim, "SERIAL", profile, front,
                      read_latency, texture)
    wall = time.monotonic() - started
    result = report["results"][0]
    beats = len(stream)
    latency = result["cycle"] - report["last_beat"]
    from_first = result["cycle"] - report["first_beat"] + 1
    total = from_first if front == "stream" else result["cycle"] - report["start"] + 1
    return {"beats": beats, "stream_clocks": report["last_beat"] - report["first_beat"] + 1, "latency": latency,
            "clocks": total, "clocks_from_first_beat": from_first, "bound": -(-width * height // 21) + latency,
            "wall_s": round(wall, 2), "sim_clocks_per_s": round(total / wall, 1)}


def model_milliseconds(repeats: int = 5) -> float:
    """The golden model on one 1242x375 pair, one thread (OMP/BLAS threads are not used by it)."""
    left, right = random_pair(1242, 375, 7)
    times = []
    for _ in range(repeats):
        started = time.perf_counter()
        pair_features(left, right)
        times.append(1000 * (time.perf_counter() - started))
    return round(statistics.median(times), 2)


def fmax_mhz() -> tuple[float | None, str]:
    fpga = REPO_ROOT / "reports" / "fpga.json"
    if fpga.is_file():
        return json.loads(fpga.read_text()).get("fmax_mhz"), "ECP5 (reports/fpga.json)"
    area = REPO_ROOT / "reports" / "area.json"
    if area.is_file():
        entries = json.loads(area.read_text())
        top = entries.get("whole block, speed profile", entries.get("whole block, squarer SERIAL", {}))
        return top.get("osu018_fmax_mhz"), "OSU 0.18 µm OpenSTA estimate (reports/area.json)"
    return None, "none measured"


def run(out: Path, sizes: tuple = SIZES) -> dict:
    os.environ.pop("WAVES", None)
    fmax, fmax_source = fmax_mhz()
    rows = {}
    for width, height in sizes:
        print(f"simulating {width}x{height} ...", file=sys.stderr, flush=True)
        row = frame_clocks(width, height, "verilator")
        row["ms_at_fmax"] = round(1000 * row["clocks"] / (fmax * 1e6), 3) if fmax else None
        row["ms_at_1_2_ghz"] = round(1000 * row["clocks"] / PAPER_CLOCK_HZ, 4)
        row["ms_at_1_2_ghz_four_blocks"] = round(1000 * (row["clocks"] - row["latency"]) / 4 / PAPER_CLOCK_HZ, 4)
        row["paper_ms"] = PAPER_MS.get(f"{width}x{height}")
        rows[f"{width}x{height}"] = row
    area_rows = {}
    for width, height in sizes:
        print(f"simulating {width}x{height}, area profile ...", file=sys.stderr, flush=True)
        row = frame_clocks(width, height, "verilator", "AREA")
        area_rows[f"{width}x{height}"] = {k: row[k] for k in ("beats", "stream_clocks", "latency", "clocks", "bound")}
    sram_rows: dict = {}
    for latency, sram_sizes in SRAM_RUNS.items():
        for width, height in (size for size in sram_sizes if size in sizes):
            name = f"{width}x{height}"
            print(f"simulating {name} through the SRAM front end, READ_LATENCY {latency} ...", file=sys.stderr, flush=True)
            row = frame_clocks(width, height, "verilator", "SPEED", "sram", latency)
            sram_rows[f"{name}, READ_LATENCY {latency}"] = {
                **{k: row[k] for k in ("beats", "latency", "clocks", "clocks_from_first_beat")},
                "read_latency": latency, "stream_clocks_per_frame": rows[name]["clocks"],
                "extra_over_stream": row["clocks"] - rows[name]["clocks"]}
    texture_rows = texture_frames(sizes)
    icarus = frame_clocks(320, 240, "icarus")
    result = {"frames": rows, "area_profile_frames": area_rows, "sram_front_end_frames": sram_rows,
              "texture_frames": texture_rows,
              "fmax_mhz": fmax, "fmax_source": fmax_source,
              # Per run, start-up and APB loading included: the largest frame for Verilator, 320x240 for Icarus.
              "sim_speed_clocks_per_s": {"verilator": max(rows.values(), key=lambda r: r["clocks"])["sim_clocks_per_s"],
                                         "icarus": icarus["sim_clocks_per_s"]},
              "model_ms_per_1242x375_pair": model_milliseconds()}
    out.mkdir(parents=True, exist_ok=True)
    (out / "bench.json").write_text(json.dumps(result, indent=2) + "\n")
    lines = ["# Clocks per frame (predstereo_top, Verilator)", "", "Speed profile (the default build):", "",
             f"Fmax used: {fmax} MHz ({fmax_source}).", "",
             "| frame | beats | clocks first beat to result | latency | bound ceil(N/21)+latency | ms at Fmax | ms at 1.2 GHz | paper ms |",
             "|---|---|---|---|---|---|---|---|"]
    for name, r in rows.items():
        lines.append(f"| {name} | {r['beats']} | {r['clocks']} | {r['latency']} | {r['bound']} | {r['ms_at_fmax']} | "
                     f"{r['ms_at_1_2_ghz']} | {r['paper_ms'] or '-'} |")
    lines += ["", "Area profile (PROFILE \"AREA\", the ASIC build):", "",
              "| frame | beats | clocks first beat to result | latency | bound ceil(N/21)+latency |", "|---|---|---|---|---|"]
    lines += [f"| {name} | {r['beats']} | {r['clocks']} | {r['latency']} | {r['bound']} |" for name, r in area_rows.items()]
    lines += ["", "SRAM front end (predstereo_sram_top, speed profile): clocks from the reader taking its start to the "
              "result, against the stream's first beat to result (goal: at most READ_LATENCY + 2 more):", "",
              "| frame | READ_LATENCY | clocks start to result | stream clocks | extra | latency after last beat |",
              "|---|---|---|---|---|---|"]
    lines += [f"| {name.split(',')[0]} | {r['read_latency']} | {r['clocks']} | {r['stream_clocks_per_frame']} | "
              f"{r['extra_over_stream']} | {r['latency']} |" for name, r in sram_rows.items()]
    lines += ["", "TEXTURE = 1 (SPEC section 8; the six-feature trees of rtl/init/texture):", "",
              "| frame | profile | beats | clocks first beat to result | latency | bound ceil(N/21)+latency |",
              "|---|---|---|---|---|---|"]
    lines += [f"| {name.split(',')[0]} | {r['profile']} | {r['beats']} | {r['clocks']} | {r['latency']} | {r['bound']} |"
              for name, r in texture_rows.items()]
    lines += ["", f"Simulation speed: Verilator {result['sim_speed_clocks_per_s']['verilator']:.0f} clocks/s, "
              f"Icarus {result['sim_speed_clocks_per_s']['icarus']:.0f} clocks/s (wall clock on this machine, start-up included; "
              "Verilator on the 3840x2160 frame, Icarus on 320x240).",
              f"Golden model: {result['model_ms_per_1242x375_pair']} ms per 1242x375 pair on one core (paper's block: 10 ms)."]
    (out / "bench.md").write_text("\n".join(lines) + "\n")
    plot(rows, out / "bench.png")
    return result


def texture_frames(sizes: tuple = SIZES) -> dict:
    """Clocks per frame of a TEXTURE = 1 build, in both profiles."""
    out = {}
    for profile in ("SPEED", "AREA"):
        for width, height in (size for size in TEXTURE_SIZES if size in sizes):
            print(f"simulating {width}x{height}, TEXTURE 1, {profile} ...", file=sys.stderr, flush=True)
            row = frame_clocks(width, height, "verilator", profile, texture=1)
            out[f"{width}x{height}, {profile}"] = {"profile": profile,
                                                    **{k: row[k] for k in ("beats", "stream_clocks", "latency", "clocks", "bound")}}
    return out


def plot(rows: dict, path: Path) -> None:
    from ..figures import plt, save_figure  # matplotlib only when plotting

    names = list(rows)
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.bar(names, [rows[n]["ms_at_1_2_ghz"] for n in names], color="tab:blue", label="this block at 1.2 GHz")
    ax.set_ylabel("time per frame (ms)")
    ax.set_title("Time per frame against image size (paper Fig. 4)")
    for n, paper in (("1242x375", 10.0), ("2360x1992", 24.0)):
        if n in rows:
            ax.scatter([n], [paper], color="tab:red", zorder=3, label=f"paper {n}: {paper} ms")
    ax.set_yscale("log")
    ax.legend()
    save_figure(fig, path)


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="python -m predstereo.perf.clocks_per_frame", description=__doc__.split("\n\n")[0])
    parser.parse_args(argv)
    try:
        run(REPO_ROOT / "reports")
    except InputError as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
