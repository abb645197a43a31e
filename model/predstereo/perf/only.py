# SPDX-License-Identifier: Apache-2.0
"""The `--only NAME;NAME` option of the flows that run a list of named jobs (make area, make fpga)."""

from __future__ import annotations

from collections.abc import Iterable

from ..errors import InputError


def only_names(only: str | None, known: Iterable[str], what: str) -> list[str]:
    """The ';'-separated names of `only` (none: every job), each one of `known`, else one line naming the rest."""
    known = list(known)
    names = [n for n in (only or "").split(";") if n]
    unknown = [n for n in names if n not in known]
    if unknown:
        raise InputError(f"unknown {what} {unknown}; known: {known}")
    return names
