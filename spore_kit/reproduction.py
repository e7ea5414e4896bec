"""The paper's numbers beside spore-kit's: Kaiser et al. 2019, measured from collected sweeps.

Each `PaperNumber` names a quantity the paper reports (its value read from the text or the
figures, "~" where read off a curve), the sweep directory under an arm's folder that
measures it, the condition, and issue 12's target for it. `compare` measures every one from
the collected tables (`sweep.parquet`) as mean +- s.e.m. over seeds: a window's mean of a
per-bin metric per seed (each episode once for a per-episode metric such as time on lane),
or the metric in the bin ending at a time point.

A results folder holds one folder per arm (a variant of the rule run through the same
sweeps, e.g. `as_stated/`, `baseline/`) beside the reference sweeps all arms share
(`random/`): `arms` finds them, `compare(arm, shared=results)` reads a sweep the arm lacks
from the shared folder.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from pathlib import Path

import pandas as pd

from spore_kit import registry
from spore_kit.sweeps import SNAPSHOTS, job_means, load_sweep, mean_sem, signed_rank_p
from spore_kit.runtime.tables import at_times

__all__ = ["PaperNumber", "KAISER2019", "ARMS", "sweeps_in", "arms", "measure", "compare", "markdown", "overview"]

HOUR = 3600.0


@dataclasses.dataclass(frozen=True)
class PaperNumber:
    """One number of the paper and how spore-kit measures it.

    `window` (t0, t1) averages the bins ending in (t0, t1]; a time point is the window
    (t - bin, t]; a window (t, t) is the synapse snapshot at t (`weak_synapses` only: the
    count with w < 0.07 in `snapshots.parquet`, exact where bins do not end at t).
    `met(measured, reference)` says whether issue 12's target is met,
    given the measured mean and the mean of the row labelled `reference` (or None).
    `paired`: the target claims this row exceeds `reference` seed by seed (seed n's random
    policy is seed n's initial network, frozen; annealing on and off start from the same
    network), and `compare` gives the exact one-sided signed-rank p over the seeds both have."""

    label: str
    paper: str  # as the paper gives it
    sweep: str  # sub-directory of the results folder
    task: str
    metric: str
    window: tuple[float, float]
    condition: dict = dataclasses.field(default_factory=dict)
    target: str = ""
    met: Callable[[float, float | None], bool] | None = None
    reference: str | None = None  # label of the row `met` compares with
    paired: bool = False  # the target claims this row above `reference`, seed for seed


_REACH_LAST_HOUR = (4 * HOUR, 5 * HOUR)
_LANE_LAST_HOUR = (4 * HOUR, 5 * HOUR)


def _within(value: float, fraction: float) -> Callable[[float, float | None], bool]:
    return lambda m, _: abs(m - value) <= fraction * value


KAISER2019 = [
    PaperNumber("reaching, random policy: reaches per 250 s", "~10 (implied)", "random", "reaching", "reaches",
                (0, 5 * HOUR), {"policy": "random"}, "(issue 11) 10 +- 5", lambda m, _: 5 <= m <= 15),
    PaperNumber("reaching, c_p = 0: reaches per 250 s, last hour of 5 h", "~90", "reaching", "reaching", "reaches",
                _REACH_LAST_HOUR, {"synapse.cp": 0.0}, ">= 60 and >= 5x random",
                lambda m, r: m >= 60 and r is not None and m >= 5 * r, "reaching, random policy: reaches per 250 s",
                paired=True),
    PaperNumber("reaching, c_p = 0.25: reaches per 250 s, last hour of 5 h", "~60", "reaching", "reaching", "reaches",
                _REACH_LAST_HOUR, {"synapse.cp": 0.25}, "above random",
                lambda m, r: r is not None and m > r, "reaching, random policy: reaches per 250 s", paired=True),
    PaperNumber("reaching, c_p = 1: reaches per 250 s, last hour of 5 h", "~10", "reaching", "reaching", "reaches",
                _REACH_LAST_HOUR, {"synapse.cp": 1.0}, "(13 h: within 2x of random)"),
    PaperNumber("reaching, c_p = 1: reaches per 250 s, last hour of 13 h", "~10", "reaching_13h", "reaching",
                "reaches", (12 * HOUR, 13 * HOUR), {"synapse.cp": 1.0}, "within 2x of random",
                lambda m, r: r is not None and r / 2 <= m <= 2 * r, "reaching, random policy: reaches per 250 s"),
    PaperNumber("reaching, c_p = 0: weak synapses (w < 0.07) at 0 h", "3329 of 23040", "reaching", "reaching",
                "weak_synapses", (0, 0), {"synapse.cp": 0.0}),
    PaperNumber("reaching, c_p = 0: weak synapses at 1 h", "7557", "reaching", "reaching", "weak_synapses",
                (HOUR, HOUR), {"synapse.cp": 0.0}, "7557 +- 30%", _within(7557, 0.3)),
    PaperNumber("reaching, c_p = 0: weak synapses at 5 h", "14753", "reaching", "reaching", "weak_synapses",
                (5 * HOUR, 5 * HOUR), {"synapse.cp": 0.0}, "14753 +- 30%", _within(14753, 0.3)),
    PaperNumber("lane, random policy: time on lane (s)", "~10", "random", "lane_following", "time_on_lane_s",
                (0, 5 * HOUR), {"policy": "random"}, "(issue 11) 10 +- 5", lambda m, _: 5 <= m <= 15),
    PaperNumber("lane, annealing off: time on lane (s), last hour of 5 h", "~10", "lane_following", "lane_following",
                "time_on_lane_s", _LANE_LAST_HOUR, {"synapse.anneal": False}, "within 2x of random",
                lambda m, r: r is not None and r / 2 <= m <= 2 * r, "lane, random policy: time on lane (s)"),
    PaperNumber("lane, annealing on: time on lane (s), last hour of 5 h", "~60", "lane_following", "lane_following",
                "time_on_lane_s", _LANE_LAST_HOUR, {"synapse.anneal": True}, ">= 40 and >= 3x annealing off",
                lambda m, r: m >= 40 and r is not None and m >= 3 * r,
                "lane, annealing off: time on lane (s), last hour of 5 h", paired=True),
    # not in the paper: the distance driven along the right lane per episode, which a policy
    # that stays on the road without following the lane (the annealed seed 1) cannot raise
    PaperNumber("lane, random policy: distance on lane per episode (m)", "(not in the paper)", "random",
                "lane_following", "distance_on_lane_m", (0, 5 * HOUR), {"policy": "random"}),
    PaperNumber("lane, annealing off: distance on lane per episode (m), last hour of 5 h", "(not in the paper)",
                "lane_following", "lane_following", "distance_on_lane_m", _LANE_LAST_HOUR, {"synapse.anneal": False}),
    PaperNumber("lane, annealing on: distance on lane per episode (m), last hour of 5 h", "(not in the paper)",
                "lane_following", "lane_following", "distance_on_lane_m", _LANE_LAST_HOUR, {"synapse.anneal": True}),
    PaperNumber("lane, annealing on: weak synapses at 0 h", "41 of 512", "lane_following", "lane_following",
                "weak_synapses", (0, 0), {"synapse.anneal": True}),
    PaperNumber("lane, annealing on: weak synapses at 1 h", "231", "lane_following", "lane_following",
                "weak_synapses", (HOUR, HOUR), {"synapse.anneal": True}, "231 +- 30%", _within(231, 0.3)),
    PaperNumber("lane, annealing on: weak synapses at 4 h", "342", "lane_following", "lane_following",
                "weak_synapses", (4 * HOUR, 4 * HOUR), {"synapse.anneal": True}, "342 +- 30%",
                _within(342, 0.3)),
]


WEAK = 0.07  # the paper's weak-synapse threshold, as `metrics.BinnedMetrics`


def measure(sweep: pd.DataFrame, number: PaperNumber, directory: Path | None = None) -> pd.Series:
    """Per job of `number`'s task and condition: the mean of its metric over the window
    (`sweeps.job_means`: full bins, or per episode for a per-episode metric; the weak-synapse
    counts from the sweep's `snapshots.parquet` in `directory`)."""
    rows = sweep[(sweep.task == number.task) & (sweep.metric == number.metric)]
    for key, value in number.condition.items():
        if key not in rows:
            return pd.Series(dtype=float)
        rows = rows[rows[key] == value]
    t0, t1 = number.window
    if t0 == t1:
        if directory is None or not (directory / SNAPSHOTS).exists():
            return pd.Series(dtype=float)
        snapshot = pd.read_parquet(directory / SNAPSHOTS, columns=["job", "w"], filters=at_times([t0]))
        snapshot = snapshot[snapshot.job.isin(rows.job.unique())]
        return (snapshot.w < WEAK).groupby(snapshot.job).sum().astype(float)
    return job_means(sweep[sweep.job.isin(rows.job.unique())], number.metric,
                     _per_episode(number.task).get(number.metric), (t0, t1))


def _per_episode(task: str) -> dict[str, str]:
    """The task class's per-episode metrics (`TaskConfig.per_episode`)."""
    registry.import_all()
    return registry.lookup("task", task).per_episode


# what each arm of results/kaiser2019 ran (its commands: results/kaiser2019/reproduce.md)
ARMS = {
    "as_stated": "SPORE as the paper states it: the smoothed task reward, no baseline, no normalisation",
    "baseline": "SPORE with a reward baseline: r - r_bar, r_bar the running mean over 25 s "
                "(synapse.baseline_tau=25); reaching's reward also normalised by its running mean over 750 s",
    "small_gradient": "SPORE as the paper states it with a gradient scale it does not state, c_g = 1e-4 "
                      "(synapse.c_g=0.0001; the module's default 1), where |c_g g| meets the prior's pull",
    "tiny_gradient": "SPORE as the paper states it with c_g = 1e-6 (synapse.c_g=0.000001), where c_p = 1 "
                     "keeps every weight below 0.3 (docs/learning.md section 12); reaching only",
}


def sweeps_in(folder: str | Path) -> list[Path]:
    """The collected sweeps (folders with a `sweep.parquet`) directly under `folder`, sorted."""
    return sorted(p.parent for p in Path(folder).glob("*/sweep.parquet"))


def arms(results: str | Path) -> list[Path]:
    """The arm folders of a results folder: those holding collected sweeps in sub-folders."""
    return sorted(p for p in Path(results).iterdir() if p.is_dir() and sweeps_in(p))


def compare(results: str | Path, numbers: list[PaperNumber] = KAISER2019, shared: str | Path | None = None) -> pd.DataFrame:
    """One row per paper number: the paper's value, spore-kit's mean, s.e.m., n, per-seed
    values, the target and whether it is met (None where there is no target or no data), and
    for a `paired` number the signed-rank p and the number of seeds paired (NaN, 0 otherwise).
    A sweep `results` lacks (the random reference) is read from `shared` if given."""
    results = Path(results)
    sweeps: dict[str, pd.DataFrame | None] = {}
    places: dict[str, Path] = {}
    per_seed: dict[str, pd.Series] = {}
    rows = []
    for number in numbers:
        if number.sweep not in sweeps:
            path = results / number.sweep
            if not (path / "sweep.parquet").exists() and shared is not None:
                path = Path(shared) / number.sweep
            places[number.sweep] = path
            sweeps[number.sweep] = load_sweep(path) if (path / "sweep.parquet").exists() else None
        sweep = sweeps[number.sweep]
        per_job = measure(sweep, number, places[number.sweep]) if sweep is not None else pd.Series(dtype=float)
        if len(per_job):
            per_seed[number.label] = per_job.rename(index=sweep.groupby("job").seed.first())
        mean, sem, n = mean_sem(per_job)
        rows.append({"quantity": number.label, "paper": number.paper, "mean": mean, "sem": sem, "n": n,
                     "per_seed": ", ".join(_number(v) for v in per_job), "target": number.target})  # fmt: skip
    table = pd.DataFrame(rows)
    means = dict(zip(table.quantity, table["mean"]))
    met = []
    for number, mean in zip(numbers, table["mean"]):
        reference = means.get(number.reference) if number.reference else None
        ok = None if number.met is None or mean != mean or reference != reference else bool(number.met(mean, reference))
        met.append(ok)
    table["met"] = pd.Series(met, dtype=object)  # True, False or None, never numpy bools
    table["paired_p"], table["pairs"] = zip(*(_paired(per_seed, number) for number in numbers))
    return table


def _paired(per_seed: dict[str, pd.Series], number: PaperNumber) -> tuple[float, int]:
    """(one-sided signed-rank p that `number` exceeds its `reference` row, number of seeds both have)."""
    if not number.paired or number.label not in per_seed or number.reference not in per_seed:
        return float("nan"), 0
    this, other = per_seed[number.label].align(per_seed[number.reference], join="inner")
    return signed_rank_p(this - other), len(this)


def markdown(table: pd.DataFrame) -> str:
    """The comparison as a Markdown table; `seed-paired p` is `compare`'s paired_p (pairs)
    where a row is claimed to exceed another seed for seed."""
    lines = ["| quantity | paper | spore-kit: mean +- s.e.m. (n) | per seed | target | met | seed-paired p (pairs) |",
             "|---|---|---|---|---|---|---|"]
    for d in table.to_dict("records"):
        measured = _measured(d)
        paired = f"{d['paired_p']:.2g} ({d['pairs']})" if d["pairs"] else ""
        lines.append(f"| {d['quantity']} | {d['paper']} | {measured} | {d['per_seed']} | {d['target']} "
                     f"| {_verdict(d['met'])} | {paired} |")
    return "\n".join(lines) + "\n"


def overview(tables: dict[str, pd.DataFrame]) -> str:
    """Issue 12's targets at a glance, a Markdown table: one row per number with a target that
    some arm measured, one column per arm (`compare`'s tables by arm name): mean +- s.e.m. (n),
    whether it is met and its seed-paired p; a last row counts each arm's targets met of those
    it measured."""
    names = list(tables)
    first = tables[names[0]]
    scored = [i for i in range(len(first)) if any(t.met.iloc[i] is not None for t in tables.values())]
    lines = ["| quantity | paper | target | " + " | ".join(f"`{a}/`" for a in names) + " |",
             "|---|---|---|" + "---|" * len(names)]
    for i in scored:
        cells = []
        for table in tables.values():
            d = table.iloc[i]
            paired = f", paired p = {d['paired_p']:.2g}" if d["pairs"] else ""
            cells.append(_measured(d) if d["n"] == 0 else f"{_measured(d)} {_verdict(d['met'])}{paired}")
        lines.append(f"| {first.quantity.iloc[i]} | {first.paper.iloc[i]} | {first.target.iloc[i]} | " + " | ".join(cells) + " |")
    counts = [f"{sum(t.met.iloc[i] is True for i in scored)} of {sum(t.met.iloc[i] is not None for i in scored)}"
              for t in tables.values()]
    lines.append("| targets met | | | " + " | ".join(counts) + " |")
    return "\n".join(lines) + "\n"


def _measured(d) -> str:
    """A row's "mean +- s.e.m. (n)", or "no data"."""
    return "no data" if d["n"] == 0 else f"{_number(d['mean'])} +- {_number(d['sem'])} ({d['n']})"


def _verdict(met: bool | None) -> str:
    return {True: "yes", False: "**no**", None: ""}[met]


def _number(value: float) -> str:
    """3 significant digits, without exponents for counts in the thousands."""
    return f"{value:.0f}" if abs(value) >= 100 else f"{value:.3g}"
