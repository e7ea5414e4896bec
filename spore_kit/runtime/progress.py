"""A run's progress bar (tqdm's) in simulated seconds: redrawn at most every 0.1 s of wall time
on a terminal and every 5 s in a file or a pipe, so that a long job's log stays short."""

from __future__ import annotations

import sys

from tqdm import tqdm

__all__ = ["advance", "progress_bar"]

REDRAW_S = {True: 0.1, False: 5.0}  # on a terminal, elsewhere: the least wall time between two redraws


def progress_bar(total_s: float, initial_s: float = 0.0, enabled: bool = True) -> tqdm:
    return tqdm(total=round(total_s, 3), initial=round(initial_s, 3), unit="s", desc="simulated", leave=False,
                disable=not enabled, mininterval=REDRAW_S[sys.stderr.isatty()], miniters=1)  # fmt: skip


def advance(bar: tqdm, simulated_s: float, **postfix: str) -> None:
    """Move the bar to `simulated_s` with `postfix`; it redraws only when its interval has passed."""
    bar.set_postfix(postfix, refresh=False)
    bar.update(round(simulated_s, 3) - bar.n)
