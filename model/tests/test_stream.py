# SPDX-License-Identifier: Apache-2.0
"""The beat layout of SPEC section 2."""

from __future__ import annotations

import numpy as np
import pytest
from predstereo.stream import Stream, concat, pack_pair


def test_layout_of_a_known_pair() -> None:
    h, w = 2, 13  # 26 pixels: one full line of 21 and one of 5
    left = np.arange(h * w * 3, dtype=np.uint8).reshape(h, w, 3)
    right = 255 - left
    stream = pack_pair(left, right)
    assert stream.beats.shape == (2, 128)
    assert stream.last.tolist() == [False, True]
    flat_l = left.reshape(-1, 3)
    for beat in range(2):
        count = 21 if beat == 0 else 5
        for slot in range(count):
            pixel = beat * 21 + slot
            for c in range(3):
                assert stream.beats[beat, 21 * c + slot] == flat_l[pixel, c]
                assert stream.beats[beat, 64 + 21 * c + slot] == right.reshape(-1, 3)[pixel, c]
    assert stream.beats[0, 63] == 21 and stream.beats[0, 127] == 21
    assert stream.beats[1, 63] == 0x80 | 5 and stream.beats[1, 127] == 0x80 | 5


def test_kitti_frame_line_count() -> None:
    image = np.zeros((375, 1242, 3), np.uint8)
    stream = pack_pair(image, image)
    assert len(stream) == 22179  # 22,178 full lines and one of 12
    assert stream.beats[-1, 63] == 0x80 | 12


def test_words_put_byte_k_at_bits_8k() -> None:
    stream = pack_pair(np.full((1, 1, 3), 7, np.uint8), np.full((1, 1, 3), 9, np.uint8))
    word = stream.words()[0]
    for k in range(128):
        assert (word >> (8 * k)) & 0xFF == stream.beats[0, k]


def test_filler_goes_only_into_unused_slots() -> None:
    rng = np.random.default_rng(1)
    left = np.zeros((1, 3, 3), np.uint8)
    stream = pack_pair(left, left, filler=rng)
    for c in range(3):
        assert not stream.beats[0, 21 * c : 21 * c + 3].any()
    assert stream.beats[0, 3:21].any()


def test_concat_and_bad_shapes() -> None:
    one = pack_pair(np.zeros((1, 1, 3), np.uint8), np.zeros((1, 1, 3), np.uint8))
    assert len(concat([one, one])) == 2 and len(one + one) == 2
    with pytest.raises(ValueError):
        pack_pair(np.zeros((1, 1, 3), np.uint8), np.zeros((1, 2, 3), np.uint8))
    with pytest.raises(ValueError):
        Stream(np.zeros((2, 127), np.uint8), np.zeros(2, bool))
