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

# SPEC section 8: grey level (r + 2g + b) >> 2, mean step between neighbours of a line in 8.12 fixed point.
GREY_SHIFT: Final = 2
TEXTURE_FRACTION_BITS: Final = 12
TEXTURE_NAMES: Final = ("T_L", "T_R")
# Where each named feature sits in the predictor's 8-slot vector (SPEC sections 3 and 8); slot 7 reads 0.
LABEL_NAME: Final = "label"
HARDWARE_SLOTS: Final = {"B_L": 0, "K_L": 1, "B_R": 2, "K_R": 3, LABEL_NAME: 4, "T_L": 5, "T_R": 6}
