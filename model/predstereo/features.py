# SPDX-License-Identifier: Apache-2.0
"""The integer features of SPEC sections 3 and 8, bit-exact with the RTL.

Two entry points compute them: `pair_features` straight from two images, and
`stream_features`, which walks a beat stream exactly as the hardware does,
protocol errors and overflow included. On a clean stream both agree. Both
always compute the texture T_L, T_R; a TEXTURE = 0 build simply never reads them.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field

import numpy as np

from .constants import (
    BRIGHTNESS_SHIFT,
    DARK_FRACTION_BITS,
    DARK_LEVEL,
    LINE_BYTES,
    MAX_FRAME_PIXELS,
    MEAN_FRACTION_BITS,
    PIXEL_COUNT_WIDTH,
    PIXELS_PER_LINE,
    WEIGHT_B,
    WEIGHT_G,
    WEIGHT_R,
)
from .stream import Stream, status_fields
from .texture import image_texture_sums, line_step_sums, texture_from_sums


@dataclass(frozen=True)
class FrameFeatures:
    """What the datapath reports for one frame.

    T_L and T_R (SPEC section 8) are left out of `==`: a TEXTURE = 0 datapath
    reports no texture, and its bench compares whole results against this
    model; compare `texture()` explicitly where the build has it."""

    B_L: int
    K_L: int
    B_R: int
    K_R: int
    N: int
    proto_error: bool = False
    overflow: bool = False
    T_L: int = field(default=0, compare=False)
    T_R: int = field(default=0, compare=False)

    def vector(self) -> tuple[int, int, int, int]:
        """The paper's four features, slots 0..3."""
        return (self.B_L, self.K_L, self.B_R, self.K_R)

    def texture(self) -> tuple[int, int]:
        """T_L and T_R, slots 5 and 6 of a TEXTURE = 1 build."""
        return (self.T_L, self.T_R)

    def as_dict(self) -> dict[str, int | bool]:
        return asdict(self)


def means_8p8(sums: np.ndarray, n: np.ndarray) -> np.ndarray:
    """floor(S * 256 / N) per channel; 0 where N is 0 (a frame of rejected lines only)."""
    n = np.asarray(n, np.int64)
    safe = np.maximum(n, 1)[..., None]
    return np.where(n[..., None] > 0, (np.asarray(sums, np.int64) << MEAN_FRACTION_BITS) // safe, 0)


def brightness_from_means(means: np.ndarray) -> np.ndarray:
    """floor((62 m_r^2 + 177 m_g^2 + 17 m_b^2) / 2^20); int64 holds the 41-bit sum."""
    m = np.asarray(means, np.int64)
    weighted = WEIGHT_R * m[..., 0] ** 2 + WEIGHT_G * m[..., 1] ** 2 + WEIGHT_B * m[..., 2] ** 2
    return weighted >> BRIGHTNESS_SHIFT


def dark_share(dark: np.ndarray, n: np.ndarray) -> np.ndarray:
    """floor(D * 2^19 / N); 0 where N is 0."""
    n = np.asarray(n, np.int64)
    return np.where(n > 0, (np.asarray(dark, np.int64) << DARK_FRACTION_BITS) // np.maximum(n, 1), 0)


def features_from_sums(
    n: np.ndarray, sums: np.ndarray, dark: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Brightness (F, 2) and dark share (F, 2) of frames with pixel counts n (F,),
    channel sums (F, 2, 3) and dark counts (F, 2); axis 1 is left, right."""
    n = np.asarray(n, np.int64)
    b = brightness_from_means(means_8p8(sums, n[:, None]))
    k = dark_share(dark, n[:, None])
    return b, k


def image_sums(image: np.ndarray) -> tuple[np.ndarray, int]:
    """Channel sums (3,) and the number of dark pixels of one HxWx3 uint8 image."""
    pixels = image.reshape(-1, 3)
    return pixels.sum(axis=0, dtype=np.int64), int(np.count_nonzero(pixels.max(axis=1) <= DARK_LEVEL))


def pair_features(left: np.ndarray, right: np.ndarray) -> FrameFeatures:
    """Features of a clean frame, straight from the two images."""
    n = left.shape[0] * left.shape[1]
    if n == 0 or n > MAX_FRAME_PIXELS:
        raise ValueError(f"a frame holds 1 to {MAX_FRAME_PIXELS} pixels, this one {n}")
    (s_l, d_l), (s_r, d_r) = image_sums(left), image_sums(right)
    b, k = features_from_sums(np.array([n]), np.stack([s_l, s_r])[None], np.array([[d_l, d_r]]))
    (e_l, q), (e_r, _) = image_texture_sums(left), image_texture_sums(right)
    t = texture_from_sums(np.array([e_l, e_r]), q)
    return FrameFeatures(int(b[0, 0]), int(k[0, 0]), int(b[0, 1]), int(k[0, 1]), n, T_L=int(t[0]), T_R=int(t[1]))


def line_checks(stream: Stream) -> tuple[np.ndarray, np.ndarray]:
    """Per beat: the shared valid-pixel count (0 where the counts are bad) and
    whether the beat breaks the protocol (bad counts or EOF bits)."""
    count_l, eof_l, count_r, eof_r = status_fields(stream.beats)
    count_ok = (count_l == count_r) & (count_l >= 1) & (count_l <= PIXELS_PER_LINE)
    eof_ok = (eof_l == eof_r) & (eof_l == stream.last)
    return np.where(count_ok, count_l, 0), ~(count_ok & eof_ok)


def line_channels(beats: np.ndarray) -> np.ndarray:
    """(beats, 2, 3, 21): the R, G and B slots of the left and right line of every beat."""
    lines = np.stack([beats[:, :LINE_BYTES], beats[:, LINE_BYTES:]], axis=1)
    return lines[:, :, : 3 * PIXELS_PER_LINE].reshape(-1, 2, 3, PIXELS_PER_LINE)


def line_stats(channels: np.ndarray, count: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per beat: channel sums (beats, 2, 3) and dark counts (beats, 2) of the
    first `count` slots of each line, the rest ignored whatever they hold."""
    slots = np.arange(PIXELS_PER_LINE)
    valid = slots[None, :] < count[:, None]
    masked = np.where(valid[:, None, None, :], channels, 0).astype(np.int16)  # 21 * 255 fits
    dark = (channels.max(axis=2) <= DARK_LEVEL) & valid[:, None, :]
    return masked.sum(axis=3, dtype=np.int64), dark.sum(axis=2, dtype=np.int64)


def stream_features(stream: Stream, pixel_count_width: int = PIXEL_COUNT_WIDTH) -> list[FrameFeatures]:
    """The result of every complete frame (ended by tlast) of a beat stream.

    Decisions SPEC leaves open, shared with the RTL (docs/ARCHITECTURE.md):
    a line whose counts are bad adds no pixels; an EOF-bit error alone keeps
    the line; `tlast` ends the frame; the first line that would take N past
    2^width - 1 and every later line of that frame are dropped. T is taken
    over exactly the lines that count towards N.
    """
    if not stream.last.any():
        return []
    complete = int(np.flatnonzero(stream.last)[-1]) + 1
    beats, last = stream.beats[:complete], stream.last[:complete]
    count, proto = line_checks(Stream(beats, last))
    starts = np.flatnonzero(np.concatenate([[True], last[:-1]]))
    frame = np.cumsum(np.concatenate([[False], last[:-1]]))

    running = np.cumsum(count)
    before_frame = np.concatenate([[0], running])[starts][frame]
    in_frame = running - before_frame
    limit = (1 << pixel_count_width) - 1
    too_many = (count > 0) & (in_frame > limit)
    accepted = (count > 0) & ~too_many

    counted = np.where(accepted, count, 0)
    channels = line_channels(beats)
    sums, dark = line_stats(channels, counted)
    n = np.add.reduceat(counted, starts)
    b, k = features_from_sums(n, np.add.reduceat(sums, starts, axis=0), np.add.reduceat(dark, starts, axis=0))
    # A counted line of c pixels holds c - 1 pairs, so Q = N minus the lines counted.
    pairs = n - np.add.reduceat(accepted.astype(np.int64), starts)
    t = texture_from_sums(np.add.reduceat(line_step_sums(channels, counted), starts, axis=0), pairs[:, None])
    proto_frame = np.logical_or.reduceat(proto, starts)
    ovf_frame = np.logical_or.reduceat(too_many, starts)
    return [
        FrameFeatures(int(b[f, 0]), int(k[f, 0]), int(b[f, 1]), int(k[f, 1]), int(n[f]), bool(proto_frame[f]), bool(ovf_frame[f]),
                      int(t[f, 0]), int(t[f, 1]))
        for f in range(len(starts))
    ]
