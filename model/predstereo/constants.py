# SPDX-License-Identifier: Apache-2.0
"""Numbers fixed by SPEC.md; every other module takes them from here."""

from typing import Final

PIXELS_PER_LINE: Final = 21
LINE_BYTES: Final = 64
BEAT_BYTES: Final = 2 * LINE_BYTES
STATUS_BYTE: Final = 63
STATUS_COUNT_MASK: Final = 0x1F
STATUS_EOF_BIT: Final = 0x80

# SPEC section 2: more than 2^24 - 1 pixels in a frame is an overflow.
PIXEL_COUNT_WIDTH: Final = 24
MAX_FRAME_PIXELS: Final = (1 << PIXEL_COUNT_WIDTH) - 1

DARK_LEVEL: Final = 15
MEAN_FRACTION_BITS: Final = 8
DARK_FRACTION_BITS: Final = 19
BRIGHTNESS_SHIFT: Final = 20
# 0.241, 0.691, 0.068 times 256, rounded; they add up to 256.
WEIGHT_R: Final = 62
WEIGHT_G: Final = 177
WEIGHT_B: Final = 17
PAPER_COEFFS: Final = (0.241, 0.691, 0.068)

FEATURE_NAMES: Final = ("B_L", "K_L", "B_R", "K_R")
FEATURE_WIDTH: Final = 20
