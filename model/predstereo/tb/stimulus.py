# SPDX-License-Identifier: Apache-2.0
"""Stereo frames for regressions: random sizes and contents, the extremes, and
streams with each kind of protocol error."""

from __future__ import annotations

import os

import numpy as np

from ..constants import LINE_BYTES, STATUS_BYTE, STATUS_COUNT_MASK, STATUS_EOF_BIT
from ..stream import Stream, pack_pair

SEED_ENV = "PREDSTEREO_SEED"
COUNT_CLEAR = 0xFF ^ STATUS_COUNT_MASK
EOF_CLEAR = 0xFF ^ STATUS_EOF_BIT


def bench_rng(default_seed: int) -> tuple[np.random.Generator, int]:
    """A generator seeded from PREDSTEREO_SEED, or `default_seed`; the seed is returned to be logged."""
    seed = int(os.environ.get(SEED_ENV, default_seed))
    return np.random.default_rng(seed), seed


def random_image(rng: np.random.Generator, height: int, width: int, kind: str = "random") -> np.ndarray:
    shape = (height, width, 3)
    if kind == "black":
        return np.zeros(shape, np.uint8)
    if kind == "white":
        return np.full(shape, 255, np.uint8)
    if kind == "dark":
        return rng.integers(0, 16, shape, dtype=np.uint8)
    if kind == "mixed":
        # Dark and bright regions side by side, so dark counts fall anywhere in 0..21 per line.
        image = rng.integers(0, 256, shape, dtype=np.uint8)
        mask = rng.random((height, width)) < rng.random()
        image[mask] = rng.integers(0, 16, (int(mask.sum()), 3), dtype=np.uint8)
        return image
    return rng.integers(0, 256, shape, dtype=np.uint8)


def random_pair(rng: np.random.Generator, height: int, width: int, kind: str = "random") -> Stream:
    """One frame; unused slots of the last line hold noise, which the block must ignore."""
    return pack_pair(random_image(rng, height, width, kind), random_image(rng, height, width, kind), filler=rng)


def random_size(rng: np.random.Generator, max_pixels: int) -> tuple[int, int]:
    height = int(rng.integers(1, 64))
    width = int(rng.integers(1, max(2, max_pixels // height)))
    return height, width


PROTOCOL_ERRORS = (
    "count_mismatch",
    "count_zero",
    "count_too_big",
    "eof_left_right",
    "eof_without_tlast",
    "tlast_without_eof",
)


def with_protocol_error(stream: Stream, kind: str, rng: np.random.Generator) -> Stream:
    """A copy of a one-frame stream broken in one way at a random beat."""
    beats, last = stream.beats.copy(), stream.last.copy()
    n = len(beats)
    at = int(rng.integers(0, n))
    left, right = STATUS_BYTE, LINE_BYTES + STATUS_BYTE
    if kind == "count_mismatch":
        count = int(beats[at, left] & STATUS_COUNT_MASK)
        beats[at, right] = (beats[at, right] & COUNT_CLEAR) | (count % 21 + 1)
    elif kind == "count_zero":
        beats[at, left] &= COUNT_CLEAR
        beats[at, right] &= COUNT_CLEAR
    elif kind == "count_too_big":
        bad = int(rng.integers(22, 32))
        for byte in (left, right):
            beats[at, byte] = (beats[at, byte] & COUNT_CLEAR) | bad
    elif kind == "eof_left_right":
        beats[at, right] ^= STATUS_EOF_BIT
    elif kind == "eof_without_tlast":
        # An EOF bit on both sides mid-frame: tlast, not the status byte, ends the frame.
        at = int(rng.integers(0, max(1, n - 1)))
        if at == n - 1:
            beats[at, left] &= EOF_CLEAR
            beats[at, right] &= EOF_CLEAR
        else:
            beats[at, left] |= STATUS_EOF_BIT
            beats[at, right] |= STATUS_EOF_BIT
    elif kind == "tlast_without_eof":
        beats[-1, left] &= EOF_CLEAR
        beats[-1, right] &= EOF_CLEAR
    else:
        raise ValueError(f"unknown protocol error {kind!r}")
    return Stream(beats, last)
