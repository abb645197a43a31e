# SPDX-License-Identifier: Apache-2.0
"""Packing a stereo pair into the 128-byte beats of SPEC section 2.

A beat holds one 64-byte line of each image: 21 R bytes, 21 G bytes, 21 B
bytes and a status byte (valid-pixel count in bits 4:0, end of frame in
bit 7). Lines run over the image in raster order and ignore row boundaries.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .constants import (
    BEAT_BYTES,
    LINE_BYTES,
    PIXELS_PER_LINE,
    STATUS_BYTE,
    STATUS_COUNT_MASK,
    STATUS_EOF_BIT,
)


@dataclass(frozen=True)
class Stream:
    """Beats as bytes (`beats[i, k]` is byte k of beat i) and their `tlast`."""

    beats: np.ndarray
    last: np.ndarray

    def __post_init__(self) -> None:
        if self.beats.ndim != 2 or self.beats.shape[1] != BEAT_BYTES:
            raise ValueError(f"beats must be (n, {BEAT_BYTES}), got {self.beats.shape}")
        if self.last.shape != (self.beats.shape[0],):
            raise ValueError("last must have one entry per beat")

    def __len__(self) -> int:
        return int(self.beats.shape[0])

    def __add__(self, other: Stream) -> Stream:
        return concat([self, other])

    def words(self) -> list[int]:
        """Each beat as the integer driven onto `s_axis_tdata` (byte k at bits 8k+7:8k)."""
        raw = np.ascontiguousarray(self.beats).tobytes()
        return [int.from_bytes(raw[i : i + BEAT_BYTES], "little") for i in range(0, len(raw), BEAT_BYTES)]


def concat(streams: list[Stream]) -> Stream:
    return Stream(
        np.concatenate([s.beats for s in streams]) if streams else np.zeros((0, BEAT_BYTES), np.uint8),
        np.concatenate([s.last for s in streams]) if streams else np.zeros(0, bool),
    )


def lines_of(image: np.ndarray, filler: np.random.Generator | None = None) -> np.ndarray:
    """One image as (lines, 64) bytes with status; unused slots hold zeros or `filler` noise."""
    pixels = image.reshape(-1, 3)
    count = pixels.shape[0]
    n_lines = -(-count // PIXELS_PER_LINE)
    padded = np.zeros((n_lines * PIXELS_PER_LINE, 3), np.uint8)
    if filler is not None:
        padded[:] = filler.integers(0, 256, padded.shape, dtype=np.uint8)
    padded[:count] = pixels
    out = np.zeros((n_lines, LINE_BYTES), np.uint8)
    # (line, slot, channel) -> (line, channel, slot): R bytes first, then G, then B.
    out[:, :STATUS_BYTE] = padded.reshape(n_lines, PIXELS_PER_LINE, 3).transpose(0, 2, 1).reshape(n_lines, -1)
    valid = np.full(n_lines, PIXELS_PER_LINE, np.uint8)
    valid[-1] = count - (n_lines - 1) * PIXELS_PER_LINE
    out[:, STATUS_BYTE] = valid
    out[-1, STATUS_BYTE] |= STATUS_EOF_BIT
    return out


def pack_pair(left: np.ndarray, right: np.ndarray, filler: np.random.Generator | None = None) -> Stream:
    """A stereo pair (two HxWx3 uint8 arrays of one size) as one frame of beats."""
    if left.shape != right.shape or left.ndim != 3 or left.shape[2] != 3 or left.dtype != np.uint8:
        raise ValueError(f"expected two HxWx3 uint8 images of one size, got {left.shape} {left.dtype} and {right.shape} {right.dtype}")
    if left.shape[0] * left.shape[1] == 0:
        raise ValueError("an empty image has no pixels to stream")
    beats = np.concatenate([lines_of(left, filler), lines_of(right, filler)], axis=1)
    last = np.zeros(beats.shape[0], bool)
    last[-1] = True
    return Stream(beats, last)


def status_fields(beats: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Counts and EOF bits of the left and right status bytes of every beat."""
    status_l = beats[:, STATUS_BYTE]
    status_r = beats[:, LINE_BYTES + STATUS_BYTE]
    return (
        (status_l & STATUS_COUNT_MASK).astype(np.int64),
        (status_l & STATUS_EOF_BIT) != 0,
        (status_r & STATUS_COUNT_MASK).astype(np.int64),
        (status_r & STATUS_EOF_BIT) != 0,
    )
