# SPDX-License-Identifier: Apache-2.0
"""The labelled stereo dataset: sources, weather augmentation, the two algorithms, 3-pixel-error labels."""
