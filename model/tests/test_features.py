# SPDX-License-Identifier: Apache-2.0
"""The integer features: image path = stream path = a pure-Python reading of
SPEC, and close to the paper's float definitions within stated bounds."""

from __future__ import annotations

import math

import numpy as np
import pytest
from predstereo.constants import MAX_FRAME_PIXELS, PAPER_COEFFS, WEIGHT_B, WEIGHT_G, WEIGHT_R
from predstereo.features import FrameFeatures, pair_features, stream_features
from predstereo.reference import brightness_of, dark_percent_of, float_features
from predstereo.sim.stimulus import PROTOCOL_ERRORS, random_image, random_pair, with_protocol_error
from predstereo.stream import Stream, concat, pack_pair
from spec_reference import reference_stream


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


def test_protocol_errors_and_overflow_match_the_reference() -> None:
    rng = np.random.default_rng(6)
    streams = []
    for kind in PROTOCOL_ERRORS:
        for _ in range(3):
            streams.append(with_protocol_error(random_pair(rng, 3, int(rng.integers(1, 60))), kind, rng))
            streams.append(random_pair(rng, 2, 9))
    stream = concat(streams)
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
