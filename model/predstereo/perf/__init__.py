"""Synthesis, timing and performance measurements (issue: area, Fmax, clocks per frame)."""
