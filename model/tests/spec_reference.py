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


def reference_texture(beats: list[bytes], lasts: list[bool], width: int = 24) -> list[tuple[int, int]]:
    """SPEC section 8 over the lines that count towards N (section 2's rule, as above): (T_L, T_R) per frame."""
    results = []
    n, lines, steps, full = 0, 0, [0, 0], False
    for beat, last in zip(beats, lasts, strict=True):
        counts = [beat[63] & 31, beat[127] & 31]
        if counts[0] == counts[1] and 1 <= counts[0] <= 21 and not full:
            if n + counts[0] > (1 << width) - 1:
                full = True
            else:
                n += counts[0]
                lines += 1
                for side in (0, 1):
                    line = beat[64 * side : 64 * side + 64]
                    grey = [(line[p] + 2 * line[21 + p] + line[42 + p]) >> 2 for p in range(counts[0])]
                    for p in range(counts[0] - 1):
                        steps[side] += abs(grey[p + 1] - grey[p])
        if last:
            pairs = n - lines
            results.append(tuple(s * 4096 // pairs if pairs else 0 for s in steps))
            n, lines, steps, full = 0, 0, [0, 0], False
    return results


def reference_image_texture(image: list[list[tuple[int, int, int]]]) -> int:
    """T of one image given as rows of (r, g, b), cut into raster-order lines of 21 pixels."""
    pixels = [pixel for row in image for pixel in row]
    total, pairs = 0, 0
    for start in range(0, len(pixels), 21):
        grey = [(r + 2 * g + b) >> 2 for r, g, b in pixels[start : start + 21]]
        for p in range(len(grey) - 1):
            total += abs(grey[p + 1] - grey[p])
            pairs += 1
    return total * 4096 // pairs if pairs else 0
