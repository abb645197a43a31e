# SPDX-License-Identifier: Apache-2.0
"""Near-critical endpoints from nextpnr's SDF back-annotation.

nextpnr reports one critical path per clock; to see what else is close, this
reads the routed design's SDF (`nextpnr --sdf`) and runs a plain longest-path
analysis over it: cell IOPATH delays and INTERCONNECT delays (the max corner,
as nextpnr's own report uses), launch at clock-to-Q, capture at each setup
check. Endpoints are grouped by source and destination register name, so a
report says "the divider's operand to its remainder, 38 endpoints" rather
than listing flops.
"""

from __future__ import annotations

import re
from collections import defaultdict
from dataclasses import dataclass
from pathlib import Path

from ..errors import InputError

_TOKEN = re.compile(r'\s+|\(|\)|"(?:[^"\\]|\\.)*"|(?:[^\s()"\\]|\\.)+')
# nextpnr's names for the cells it made from a register: cut them back to the register.
_CELL_SUFFIX = re.compile(r"(_TRELLIS_FF_Q|_LUT4_|_CCU2C|_PFUMX|_L6MUX|\$).*")


@dataclass(frozen=True)
class EndpointGroup:
    source: str
    destination: str
    worst_ns: float
    endpoints: int


@dataclass(frozen=True)
class TimingSummary:
    worst_ns: float
    endpoints: int
    groups: list[EndpointGroup]


def _parse(text: str) -> list:
    stack: list[list] = [[]]
    for match in _TOKEN.finditer(text):
        token = match.group(0)
        if token.isspace():
            continue
        if token == "(":
            stack.append([])
        elif token == ")":
            if len(stack) < 2:
                raise InputError("unbalanced parentheses in the SDF file")
            closed = stack.pop()
            stack[-1].append(closed)
        else:
            stack[-1].append(token)
    if len(stack) != 1 or not stack[0] or not isinstance(stack[0][0], list):
        raise InputError("the SDF file is truncated or empty")
    return stack[0][0]


def _max_delay(value: list | str) -> float:
    """The max corner of "(min:typ:max)" (parsed as a one-atom list)."""
    atom = value[0] if isinstance(value, list) else value
    return max(float(part) for part in atom.split(":") if part)


def _register(pin: str) -> str:
    instance = pin.rsplit("/", 1)[0].replace("\\", "")
    return _CELL_SUFFIX.sub("", instance)


def analyse(sdf: Path, period_ns: float, window_ns: float = 0.4, groups: int = 10) -> TimingSummary:
    """Worst arrival over all setup endpoints, and the endpoint groups within window_ns of the period."""
    if not sdf.exists():
        raise InputError(f"no SDF file at {sdf}")
    tree = _parse(sdf.read_text())
    scale = 1.0  # to ps
    edges: dict[str, list[tuple[str, float]]] = defaultdict(list)
    launch: dict[str, float] = {}
    setup: dict[str, float] = {}
    for item in tree:
        if not isinstance(item, list) or not item:
            continue
        if item[0] == "TIMESCALE":
            unit = "".join(item[1:])
            scale = {"1ps": 1.0, "10ps": 10.0, "100ps": 100.0, "1ns": 1000.0}.get(unit, 0.0)
            if not scale:
                raise InputError(f"unknown SDF timescale {unit}")
        if item[0] != "CELL":
            continue
        instance = next((sub[1] if len(sub) > 1 else "" for sub in item[1:] if sub[0] == "INSTANCE"), "")
        for sub in item[1:]:
            if sub[0] == "DELAY":
                for block in sub[1:]:
                    for entry in block[1:]:
                        if entry[0] == "IOPATH":
                            source, sink, delay = entry[1], entry[2], _max_delay(entry[3]) * scale
                            if isinstance(source, list) or source == "CLK":
                                node = f"{instance}/{sink}"
                                launch[node] = max(launch.get(node, 0.0), delay)
                            else:
                                edges[f"{instance}/{source}"].append((f"{instance}/{sink}", delay))
                        elif entry[0] == "INTERCONNECT":
                            edges[entry[1]].append((entry[2], _max_delay(entry[3]) * scale))
            elif sub[0] == "TIMINGCHECK":
                for check in sub[1:]:
                    if check[0] in ("SETUP", "SETUPHOLD"):
                        pin = check[1][-1] if isinstance(check[1], list) else check[1]
                        node = f"{instance}/{pin}"
                        setup[node] = max(setup.get(node, 0.0), _max_delay(check[3]) * scale)
    arrival, origin = _longest_paths(edges, launch)
    ends = sorted(((arrival[n] + s, n) for n, s in setup.items() if n in arrival), reverse=True)
    if not ends:
        raise InputError(f"{sdf} has no timed register-to-register path")
    period_ps = period_ns * 1000.0
    grouped: dict[tuple[str, str], list[float]] = defaultdict(list)
    for time_ps, node in ends:
        if period_ps - time_ps > window_ns * 1000.0:
            break
        grouped[(_register(origin[node]), _register(node))].append(time_ps)
    ranked = sorted(grouped.items(), key=lambda kv: -max(kv[1]))[:groups]
    return TimingSummary(worst_ns=round(ends[0][0] / 1000.0, 3), endpoints=len(ends),
                         groups=[EndpointGroup(s, d, round(max(t) / 1000.0, 3), len(t)) for (s, d), t in ranked])


def _longest_paths(edges: dict[str, list[tuple[str, float]]],
                   launch: dict[str, float]) -> tuple[dict[str, float], dict[str, str]]:
    """Arrival times over the timing graph in topological order, and each node's launching pin."""
    indegree: dict[str, int] = defaultdict(int)
    for sinks in edges.values():
        for sink, _ in sinks:
            indegree[sink] += 1
    order = [n for n in set(edges) | set(launch) if indegree[n] == 0]
    arrival = dict(launch)
    origin = {n: n for n in launch}
    k = 0
    while k < len(order):
        node = order[k]
        k += 1
        for sink, delay in edges.get(node, ()):
            if node in arrival and arrival[node] + delay > arrival.get(sink, float("-inf")):
                arrival[sink] = arrival[node] + delay
                origin[sink] = origin[node]
            indegree[sink] -= 1
            if indegree[sink] == 0:
                order.append(sink)
    return arrival, origin
