# SPDX-License-Identifier: Apache-2.0
"""The integer features: image path = stream path = a pure-Python reading of
SPEC (sections 3 and 8), and close to the paper's float definitions within stated bounds."""

from __future__ import annotations

import math

import numpy as np
import pytest
from predstereo.constants import MAX_FRAME_PIXELS, PAPER_COEFFS, WEIGHT_B, WEIGHT_G, WEIGHT_R
from predstereo.features import FrameFeatures, pair_features, stream_features
from predstereo.reference import brightness_of, dark_percent_of, float_features
from predstereo.stream import Stream, concat, pack_pair
from predstereo.tb.stimulus import PROTOCOL_ERRORS, random_image, random_pair, with_protocol_error
from spec_reference import reference_image_texture, reference_stream, reference_texture


def as_reference(stream: Stream, width: int = 24) -> list[tuple]:
    return reference_stream([bytes(b) for b in stream.beats], stream.last.tolist(), width)


def as_tuples(results: list[FrameFeatures]) -> list[tuple]:
    return [(*r.vector(), r.N, r.proto_error, r.overflow) for r in results]


@pytest.mark.parametrize("kind", ["random", "mixed", "dark", "black", "white"])
def test_image_path_equals_stream_path_and_reference(kind: str) -> None:
    rng = np.random.default_rng(5)
    for _ in range(6):
        h, w = int(rng.integers(1, 40)), int(rng.integers(1, 70))
        left, right = random_image(rng, h, w, kind), random_image(rng, h, w, kind)
        stream = pack_pair(left, right, filler=rng)
        direct = pair_features(left, right)
        assert stream_features(stream) == [direct]
        assert as_tuples([direct]) == as_reference(stream)


def protocol_error_stream(rng: np.random.Generator) -> Stream:
    """Three frames of each protocol error, each followed by a clean frame."""
    streams = []
    for kind in PROTOCOL_ERRORS:
        for _ in range(3):
            streams.append(with_protocol_error(random_pair(rng, 3, int(rng.integers(1, 60))), kind, rng))
            streams.append(random_pair(rng, 2, 9))
    return concat(streams)


def test_protocol_errors_and_overflow_match_the_reference() -> None:
    rng = np.random.default_rng(6)
    stream = protocol_error_stream(rng)
    assert as_tuples(stream_features(stream)) == as_reference(stream)
    for width in (6, 8, 10):
        big = concat([random_pair(rng, 1, int(rng.integers(1, 2 << width))) for _ in range(12)])
        got = as_tuples(stream_features(big, width))
        assert got == as_reference(big, width)
        assert any(g[-1] for g in got) and not all(g[-1] for g in got)


def test_incomplete_trailing_frame_gives_no_result() -> None:
    stream = random_pair(np.random.default_rng(0), 5, 50)
    cut = Stream(stream.beats[:-1], stream.last[:-1])
    assert stream_features(cut) == []


def test_extremes() -> None:
    white = np.full((4, 5, 3), 255, np.uint8)
    black = np.zeros((4, 5, 3), np.uint8)
    f = pair_features(white, black)
    assert f.B_L == (256 * 65280**2) >> 20 == 1_040_400 and f.K_L == 0
    assert f.B_R == 0 and f.K_R == 1 << 19
    with pytest.raises(ValueError):
        pair_features(np.zeros((0, 4, 3), np.uint8), np.zeros((0, 4, 3), np.uint8))


def test_max_pixels_fit_the_stated_widths() -> None:
    # The widths of SPEC section 3 at the largest legal frame: S fits 32 bits, features 20.
    assert 255 * MAX_FRAME_PIXELS < 2**32
    assert ((WEIGHT_R + WEIGHT_G + WEIGHT_B) * 65280**2) >> 20 < 2**20


def test_close_to_the_papers_float_definitions() -> None:
    """Bounds: weights rounded to 1/256 change brightness by at most 1.2 %,
    8.8 means lose < 1/256, the final floor loses < 0.25; K loses < 100/2^19 %."""
    rng = np.random.default_rng(7)
    worst_rel = 0.0
    for i in range(200):
        h, w = int(rng.integers(1, 60)), int(rng.integers(1, 60))
        kind = ("random", "mixed", "dark")[i % 3]
        left, right = random_image(rng, h, w, kind), random_image(rng, h, w, kind)
        feats = pair_features(left, right)
        for image, b, k in ((left, feats.B_L, feats.K_L), (right, feats.B_R, feats.K_R)):
            ref = float_features(image)
            means = image.reshape(-1, 3).mean(axis=0)
            rounded = math.sqrt(np.dot([WEIGHT_R / 256, WEIGHT_G / 256, WEIGHT_B / 256], means**2))
            got = brightness_of(b)
            assert rounded - 1 / 256 - 0.25 <= got <= rounded + 1e-9
            assert abs(got - ref.brightness) <= 0.012 * ref.brightness + 1 / 256 + 0.25
            assert 0 <= ref.dark_percent - dark_percent_of(k) < 100 / 2**19
            if ref.brightness > 20:
                worst_rel = max(worst_rel, abs(got - ref.brightness) / ref.brightness)
    assert worst_rel < 0.012
    assert sum(PAPER_COEFFS) == pytest.approx(1.0)


def rows_of(image: np.ndarray) -> list[list[tuple[int, int, int]]]:
    return [[tuple(int(v) for v in pixel) for pixel in row] for row in image]


def as_texture_reference(stream: Stream, width: int = 24) -> list[tuple[int, int]]:
    return reference_texture([bytes(b) for b in stream.beats], stream.last.tolist(), width)


@pytest.mark.parametrize("kind", ["random", "mixed", "dark", "black", "white"])
def test_texture_image_path_equals_stream_path_and_reference(kind: str) -> None:
    """Odd sizes, so lines run over row ends and most last lines are short (sizes of 21k + 1 leave a one-pixel line)."""
    rng = np.random.default_rng(11)
    sizes = [(int(rng.integers(1, 40)), int(rng.integers(1, 70))) for _ in range(8)] + [(1, 22), (2, 21), (3, 7), (1, 1), (1, 2)]
    for h, w in sizes:
        left, right = random_image(rng, h, w, kind), random_image(rng, h, w, kind)
        direct = pair_features(left, right)
        assert (direct.T_L, direct.T_R) == (reference_image_texture(rows_of(left)), reference_image_texture(rows_of(right)))
        stream = pack_pair(left, right, filler=rng)
        from_stream = stream_features(stream)
        assert from_stream == [direct] and [r.texture() for r in from_stream] == [direct.texture()]
        assert as_texture_reference(stream) == [direct.texture()]


def test_texture_over_protocol_errors_and_overflow_matches_the_reference() -> None:
    rng = np.random.default_rng(12)
    stream = protocol_error_stream(rng)
    assert [r.texture() for r in stream_features(stream)] == as_texture_reference(stream)
    for width in (6, 8, 10):
        big = concat([random_pair(rng, 1, int(rng.integers(1, 2 << width))) for _ in range(12)])
        got = stream_features(big, width)
        assert [r.texture() for r in got] == as_texture_reference(big, width)
        assert any(r.overflow for r in got) and any(r.T_L for r in got if r.overflow)


def one_pixel_lines(rng: np.random.Generator, lines: int) -> Stream:
    """A frame of `lines` lines of one valid pixel each (noise in the other slots): N = lines, Q = 0."""
    beats = rng.integers(0, 256, (lines, 128), dtype=np.uint8)
    beats[:, 63] = beats[:, 127] = 1
    beats[-1, 63] |= 0x80
    beats[-1, 127] |= 0x80
    last = np.zeros(lines, bool)
    last[-1] = True
    return Stream(beats, last)


def test_texture_is_zero_without_pairs_or_without_steps() -> None:
    rng = np.random.default_rng(13)
    stream = concat([one_pixel_lines(rng, k) for k in (1, 2, 30)])
    got = stream_features(stream)
    assert [r.N for r in got] == [1, 2, 30] and all(r.texture() == (0, 0) for r in got)
    assert as_texture_reference(stream) == [(0, 0)] * 3
    assert pair_features(np.full((1, 1, 3), 200, np.uint8), np.zeros((1, 1, 3), np.uint8)).texture() == (0, 0)
    for value in (0, 17, 255):
        flat = np.full((13, 29, 3), value, np.uint8)
        assert pair_features(flat, flat).texture() == (0, 0)
    # Grey steps of 255 between every pair: the largest T, which fits 20 bits.
    stripes = np.zeros((7, 30, 3), np.uint8)
    stripes.reshape(-1, 3)[::2] = 255
    f = pair_features(stripes, stripes)
    assert f.T_L == f.T_R == 255 << 12 == 1_044_480 < 2**20


def test_texture_weighs_green_twice_and_only_within_a_line() -> None:
    image = np.zeros((1, 22, 3), np.uint8)
    image[0, 1] = (4, 4, 4)      # grey 4: steps 4 and 4 on the pairs (0, 1) and (1, 2)
    image[0, 21] = (0, 255, 0)   # grey 127, alone in the second line: no pair
    f = pair_features(image, image)
    assert f.T_L == (8 << 12) // 20


def test_equality_leaves_the_texture_to_an_explicit_check() -> None:
    """A TEXTURE = 0 datapath reports T as 0; its bench compares whole results, so == must not see T."""
    with_t = FrameFeatures(1, 2, 3, 4, 5, T_L=6, T_R=7)
    assert with_t == FrameFeatures(1, 2, 3, 4, 5) and with_t.texture() == (6, 7)
    assert with_t.as_dict()["T_L"] == 6
