"""Timing shared by the benchmark scripts (run as scripts, so imported as ``_timing``)."""

from __future__ import annotations

import timeit
from collections.abc import Callable


def best_time(func: Callable[[], object], repeats: int = 5) -> float:
    """Best wall time of ``repeats`` calls [s], after one warm-up call (timeit's own loop)."""
    func()
    return min(timeit.repeat(func, repeat=repeats, number=1))
