# SPDX-License-Identifier: Apache-2.0
"""Synthesis, timing and performance measurements (issue: area, Fmax, clocks per frame)."""
