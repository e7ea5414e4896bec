"""Learning speed and reliability per seed: when a run first meets its task's criterion, and
whether it still meets it at its end; over seeds, with bootstrap intervals.

A task's criterion (`TaskConfig.criterion`, (level, window_s)) is met at the end t of the first
window (t - window_s, t] whose mean of the task's performance metric reaches `level` (reaching:
60 reaches per 250 s over an hour, the paper's c_p = 0.25 level; lane following: an episode
of 60 s, the paper's annealed level, read as the bin's mean episode, a lower bound of its
longest). A run keeps it when its last hour (`KEEP_S`, per episode for a per-episode metric,
as `comparison.md` measures) still reaches `level`.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable

import numpy as np
import pandas as pd

from spore_kit.results import TaskDeclaration, full_bins, job_means

__all__ = ["KEEP_S", "time_to_criterion", "keeps", "lost_at", "falls", "below_initial", "bootstrap_interval",
           "SeedSpeed", "per_seed", "of_task", "summary", "criterion_text", "markdown"]

KEEP_S = 3600.0  # the last hour: what a run keeps


def time_to_criterion(curve: pd.Series, level: float, window_s: float) -> float:
    """The end (s) of the first full window of `window_s` over `curve` (a metric per bin,
    indexed by bin end, bins from 0) whose mean reaches `level`; window_s <= one bin: the
    first bin that reaches it. inf if none does."""
    curve = curve.sort_index()
    ends = curve.index.to_numpy(dtype=float)
    values = curve.to_numpy(dtype=float)
    for i, t in enumerate(ends):
        if t < window_s - 1e-9:
            continue
        inside = (ends > t - window_s + 1e-9) & (ends <= t + 1e-9)
        if not inside.any():
            inside[i] = True
        if values[inside].mean() >= level:
            return float(t)
    return math.inf


def keeps(last_window: float, first: float, level: float) -> bool:
    """A run keeps the criterion: it met it (`first` finite) and its last window's mean
    (`last_window`) still reaches `level`."""
    return bool(math.isfinite(first) and last_window >= level)


def lost_at(curve: pd.Series, level: float, window_s: float) -> float:
    """When a run that met the criterion lost it for good: the end of the first bin after the
    last bin at or above `level` (`curve` as in `time_to_criterion`). inf if the last bin still
    reaches `level`, NaN if the run never met the criterion."""
    curve = curve.sort_index()
    first = time_to_criterion(curve, level, window_s)
    if not math.isfinite(first):
        return math.nan
    ends = curve.index.to_numpy(dtype=float)
    good = np.flatnonzero(curve.to_numpy(dtype=float) >= level)
    return math.inf if good[-1] == ends.size - 1 else float(ends[good[-1] + 1])


def falls(curve: pd.Series, level: float) -> int:
    """How often `curve` falls from at or above `level` in one bin to below it in the next: a
    policy found and lost counts once per loss."""
    above = curve.sort_index().to_numpy(dtype=float) >= level
    return int(np.sum(above[:-1] & ~above[1:]))


def below_initial(last: float, initial: float, fraction: float = 0.5) -> bool:
    """A run ends below `fraction` of its own initial network's level (`initial`, the same
    seed's frozen initial weights): learning made the policy worse."""
    return bool(last < fraction * initial)


def bootstrap_interval(values, statistic: Callable[[np.ndarray], float], draws: int = 10_000,
                       confidence: float = 0.95, seed: int = 0) -> tuple[float, float]:
    """Percentile bootstrap interval of `statistic` over `values` resampled with replacement
    (the seeds), `draws` times from a fixed generator: (low, high); NaN for no values. An inf
    value (a seed that never met a criterion) stays inf in the draws it is part of."""
    values = np.asarray(values, dtype=float)
    if values.size == 0:
        return float("nan"), float("nan")
    rng = np.random.default_rng(seed)
    stats = np.array([statistic(values[rng.integers(0, values.size, values.size)]) for _ in range(draws)])
    tail = (1 - confidence) / 2  # quantiles read off the draws, not interpolated: a draw may be inf
    low, high = np.quantile(stats, [tail, 1 - tail], method="inverted_cdf")
    return float(low), float(high)


@dataclasses.dataclass(frozen=True)
class SeedSpeed:
    """Over the seeds of one condition: the first time each met the criterion (s; inf: never),
    whether each kept it, the share that met and that kept it with bootstrap intervals, the
    median time with its interval, and the runs' end (s)."""

    first_s: pd.Series
    kept: pd.Series
    end_s: float

    @property
    def n(self) -> int:
        return len(self.first_s)

    def share_met(self) -> float:
        return float(np.isfinite(self.first_s).mean()) if self.n else float("nan")

    def share_kept(self) -> float:
        return float(self.kept.mean()) if self.n else float("nan")

    def share_kept_interval(self) -> tuple[float, float]:
        return bootstrap_interval(self.kept.astype(float), np.mean)

    def median_s(self) -> float:
        return float(np.median(self.first_s)) if self.n else float("nan")

    def median_interval(self) -> tuple[float, float]:
        return bootstrap_interval(self.first_s, np.median)


def per_seed(rows: pd.DataFrame, metric: str, level: float, window_s: float,
             episodes: str | None = None) -> SeedSpeed:
    """`SeedSpeed` of the jobs in `rows` (one task's and condition's rows of a collected sweep),
    indexed by seed: the first window reaching `level` (`time_to_criterion` over full bins)
    and whether the last hour (`job_means`, per episode where `episodes` counts them) does."""
    rows = rows.sort_values("t_s")
    curves = full_bins(rows[rows.metric == metric])
    seeds = rows.groupby("job").seed.first() if "seed" in rows else rows.groupby("job").job.first()
    first, kept, end = {}, {}, 0.0
    for job, curve in curves.groupby("job"):
        t_end = float(curve.t_s.max())
        end = max(end, t_end)
        first[job] = time_to_criterion(curve.set_index("t_s").value, level, window_s)
        last = job_means(rows[rows.job == job], metric, episodes, (t_end - KEEP_S, t_end)).iloc[0]
        kept[job] = keeps(float(last), first[job], level)
    first_s = pd.Series(first, dtype=float).rename(index=seeds).sort_index()
    kept_s = pd.Series(kept, dtype=bool).rename(index=seeds).sort_index()
    return SeedSpeed(first_s, kept_s, end)


def of_task(rows: pd.DataFrame, task: TaskDeclaration) -> SeedSpeed:
    """`per_seed` of one condition's `rows` against the task's declared criterion and metric."""
    level, window = task.criterion
    return per_seed(rows, task.performance, level, window, task.per_episode.get(task.performance))


_UNITS = {"reaches": "reaches per 250 s", "time_on_lane_s": "s per episode"}


def criterion_text(task: TaskDeclaration) -> str:
    """The task's declared criterion in words, e.g. "60 reaches per 250 s over 1 h"."""
    level, window = task.criterion
    unit = _UNITS.get(task.performance, task.performance)
    return f"{level:g} {unit}" + (f" over {window / 3600:g} h" if window else " in a bin")


def summary(speed: SeedSpeed) -> dict[str, str]:
    """`speed` as text cells: seeds that met the criterion, the median time to it (h) with its
    95% bootstrap interval, the share that kept it with its interval, per-seed times (h)."""
    def hours(t: float) -> str:
        return f"> {speed.end_s / 3600:.3g}" if not math.isfinite(t) else f"{t / 3600:.2g}"

    lo, hi = speed.median_interval()
    klo, khi = speed.share_kept_interval()
    return {"met": f"{int(np.isfinite(speed.first_s).sum())} of {speed.n}",
            "median_h": f"{hours(speed.median_s())} [{hours(lo)}, {hours(hi)}]",
            "kept": f"{speed.share_kept():.0%} [{klo:.0%}, {khi:.0%}] ({int(speed.kept.sum())} of {speed.n})",
            "per_seed_h": ", ".join(hours(t) for t in speed.first_s)}  # fmt: skip


def markdown(records: list[dict[str, str]]) -> str:
    """Rows of {condition, criterion, [paper,] and `summary`'s cells} as a Markdown table; the
    paper's column where the rows have one."""
    paper = bool(records) and "paper" in records[0]
    head = ["condition", "criterion"] + (["the paper implies"] if paper else []) + [
        "seeds that met it", "median time to it, h [95% bootstrap]", "kept to the end (last hour) [95% bootstrap]",
        "time to it per seed, h"]
    keys = ["condition", "criterion"] + (["paper"] if paper else []) + ["met", "median_h", "kept", "per_seed_h"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    lines += ["| " + " | ".join(str(d[k]) for k in keys) + " |" for d in records]
    return "\n".join(lines) + "\n"
