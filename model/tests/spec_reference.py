# SPDX-License-Identifier: Apache-2.0
"""A plain, line-by-line reading of SPEC sections 2 and 3 in pure Python.

It shares nothing with the vectorised golden model, so the two can check
each other: loops and Python integers here, numpy there.
"""

from __future__ import annotations


def reference_stream(beats: list[bytes], lasts: list[bool], width: int = 24) -> list[tuple]:
    results = []
    frame: dict = {}

    def fresh() -> dict:
        return {"n": 0, "s": [[0, 0, 0], [0, 0, 0]], "d": [0, 0], "err": False, "ovf": False}

    frame = fresh()
    for beat, last in zip(beats, lasts, strict=True):
        status = (beat[63], beat[127])
        counts = [s & 31 for s in status]
        eofs = [bool(s & 128) for s in status]
        counts_ok = counts[0] == counts[1] and 1 <= counts[0] <= 21
        if not counts_ok or eofs[0] != eofs[1] or eofs[0] != last:
            frame["err"] = True
        if counts_ok and not frame["ovf"]:
            if frame["n"] + counts[0] > (1 << width) - 1:
                frame["ovf"] = True
            else:
                frame["n"] += counts[0]
                for side in (0, 1):
                    line = beat[64 * side : 64 * side + 64]
                    for p in range(counts[0]):
                        rgb = (line[p], line[21 + p], line[42 + p])
                        for c in range(3):
                            frame["s"][side][c] += rgb[c]
                        frame["d"][side] += all(v <= 15 for v in rgb)
        if last:
            feats = []
            n = frame["n"]
            for side in (0, 1):
                if n == 0:
                    feats += [0, 0]
                    continue
                m = [s * 256 // n for s in frame["s"][side]]
                feats.append((62 * m[0] ** 2 + 177 * m[1] ** 2 + 17 * m[2] ** 2) // 2**20)
                feats.append(frame["d"][side] * 2**19 // n)
            results.append((*feats, n, frame["err"], frame["ovf"]))
            frame = fresh()
    return results
