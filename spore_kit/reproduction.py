"""The paper's numbers beside spore-kit's: Kaiser et al. 2019, measured from collected sweeps.

Each `PaperNumber` names a quantity the paper reports (its value read from the text or the
figures, "~" where read off a curve), the sweep directory under an arm's folder that
measures it, the condition, and the reproduction's target for it. `compare` measures every one from
the collected tables (`sweep.parquet`) as mean +- s.e.m. over seeds: a window's mean of a
per-bin metric per seed (each episode once for a per-episode metric such as time on lane),
or the metric in the bin ending at a time point.

A results folder holds one folder per arm (the headline `presets/`, what the task presets
run, and ablations, variants of the rule run through the same sweeps, e.g. `as_stated/`,
`baseline/`) beside shared sweeps (`random/`, the reference of the arms that do not hold
their own): `arms` finds them, `compare(arm, shared=results)` reads a sweep the arm lacks
from the shared folder, then from the headline arm, and `reference_of` names the random
policy an arm is measured against. `speeds` gives each arm's learning speed and reliability per seed
(`spore_kit.learning_speed`).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from pathlib import Path

import pandas as pd

from spore_kit import learning_speed, registry
from spore_kit.results import (SNAPSHOTS, SWEEP, TaskDeclaration, job_means, load_sweep, mean_sem, read_snapshots,
                               recorded_task, signed_rank_p)
from spore_kit.runtime.tables import at_times

__all__ = ["PaperNumber", "KAISER2019", "Speed", "SPEEDS", "KEEPS", "KEEP_SHARE", "ARMS", "HEADLINE", "REFERENCE",
           "sweeps_in", "arms", "reference_of", "measure", "compare", "task_declaration", "declared_task", "seed_speeds",
           "speeds", "markdown", "overview"]

HOUR = 3600.0


@dataclasses.dataclass(frozen=True)
class PaperNumber:
    """One number of the paper and how spore-kit measures it.

    `window` (t0, t1) averages the bins ending in (t0, t1]; a time point is the window
    (t - bin, t]; a window (t, t) is the synapse snapshot at t (`weak_synapses` only: the
    count with w < 0.07 in `snapshots.parquet`, exact where bins do not end at t).
    `met(measured, reference)` says whether the target is met,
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
    heavy: bool = False  # heavy-tailed over seeds (a few seeds lap for hours): the median beside the mean


_REACH_LAST_HOUR = (4 * HOUR, 5 * HOUR)
_LANE_LAST_HOUR = (4 * HOUR, 5 * HOUR)


def _within(value: float, fraction: float) -> Callable[[float, float | None], bool]:
    return lambda m, _: abs(m - value) <= fraction * value


KAISER2019 = [
    PaperNumber("reaching, random policy: reaches per 250 s", "~10 (implied)", "random", "reaching", "reaches",
                (0, 5 * HOUR), {"policy": "random"}, "10 +- 5 (calibration)", lambda m, _: 5 <= m <= 15),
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
                (0, 5 * HOUR), {"policy": "random"}, "10 +- 5 (calibration)", lambda m, _: 5 <= m <= 15, heavy=True),
    PaperNumber("lane, annealing off: time on lane (s), last hour of 5 h", "~10", "lane_following", "lane_following",
                "time_on_lane_s", _LANE_LAST_HOUR, {"synapse.anneal": False}, "within 2x of random",
                lambda m, r: r is not None and r / 2 <= m <= 2 * r, "lane, random policy: time on lane (s)", heavy=True),
    PaperNumber("lane, annealing on: time on lane (s), last hour of 5 h", "~60", "lane_following", "lane_following",
                "time_on_lane_s", _LANE_LAST_HOUR, {"synapse.anneal": True}, ">= 40 and >= 3x annealing off",
                lambda m, r: m >= 40 and r is not None and m >= 3 * r,
                "lane, annealing off: time on lane (s), last hour of 5 h", paired=True, heavy=True),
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


@dataclasses.dataclass(frozen=True)
class Speed:
    """A condition whose learning speed and reliability per seed `speeds` measures against its
    task's criterion (`TaskConfig.criterion`), and what the paper implies for it."""

    label: str
    sweep: str
    task: str
    condition: dict
    paper: str


SPEEDS = [
    Speed("reaching, c_p = 0", "reaching", "reaching", {"synapse.cp": 0.0},
          "met within 'a few hours', kept (~90 at 5 h, mean of 8)"),
    Speed("reaching, c_p = 0.25", "reaching", "reaching", {"synapse.cp": 0.25}, "met by about 5 h (~60 at 5 h)"),
    Speed("reaching, c_p = 1, 13 h", "reaching_13h", "reaching", {"synapse.cp": 1.0}, "not met in 13 h (~10)"),
    Speed("lane, annealing on", "lane_following", "lane_following", {"synapse.anneal": True},
          "met after ~3 h, kept (~60 s at 5 h, mean of 6)"),
    Speed("lane, annealing off", "lane_following", "lane_following", {"synapse.anneal": False},
          "improvements 'not retained': kept by none"),
]
# the keep rates at a glance, against the share of seeds a bench should keep its criterion on
KEEPS, KEEP_SHARE = [SPEEDS[0], SPEEDS[3]], 0.75


WEAK = 0.07  # the paper's weak-synapse threshold, as `metrics.BinnedMetrics`


def measure(sweep: pd.DataFrame, number: PaperNumber, directory: Path | None = None) -> pd.Series:
    """Per job of `number`'s task and condition: the mean of its metric over the window
    (`results.job_means`: full bins, or per episode for a per-episode metric; the weak-synapse
    counts from the sweep's `snapshots.parquet` in `directory`)."""
    rows = _condition_rows(sweep, number.task, number.condition)
    rows = rows[rows.metric == number.metric]
    if rows.empty:
        return pd.Series(dtype=float)
    t0, t1 = number.window
    if t0 == t1:
        if directory is None or not (directory / SNAPSHOTS).exists():
            return pd.Series(dtype=float)
        snapshot = read_snapshots(directory, filters=at_times([t0]), columns=["job", "w"])
        snapshot = snapshot[snapshot.job.isin(rows.job.unique())]
        return (snapshot.w < WEAK).groupby(snapshot.job).sum().astype(float)
    return job_means(sweep[sweep.job.isin(rows.job.unique())], number.metric,
                     _per_episode(number.task).get(number.metric), (t0, t1))


def _condition_rows(sweep: pd.DataFrame, task: str, condition: dict) -> pd.DataFrame:
    """`sweep`'s rows of `task` under `condition` ({column: value}); none if a column is absent."""
    rows = sweep[sweep.task == task]
    for key, value in condition.items():
        if key not in rows:
            return rows.iloc[:0]
        rows = rows[rows[key] == value]
    return rows


def task_declaration(task: str) -> TaskDeclaration:
    """The registered task `task`'s declaration (its performance metric, per-episode metrics,
    criterion), for the sweeps collected before runs recorded theirs (`results.recorded_task`)."""
    registry.import_all()
    return TaskDeclaration.of(registry.lookup("task", task).declaration())


def declared_task(directory: str | Path, job: int, task: str) -> TaskDeclaration:
    """What job `job` of the sweep in `directory` declared (`results.recorded_task`), or for a
    sweep collected before runs recorded it, the registered task `task`'s."""
    return recorded_task(directory, job) or task_declaration(task)


def _per_episode(task: str) -> dict[str, str]:
    """The task's per-episode metrics (`TaskConfig.per_episode`)."""
    return task_declaration(task).per_episode


# the headline arm: exactly what the task presets run (spore-kit-reproduce --run)
HEADLINE = "presets"
REFERENCE = "random"  # the random policy's sweep: of an arm's own settings, or shared
# what each arm of results/kaiser2019 ran (its commands: results/kaiser2019/reproduce.md); an
# ablation that changes one task only holds that task's sweeps, the other's are the presets'
ARMS = {
    "presets": "spore-kit's presets (task=reaching, task=lane_following): SPORE with the paper's parameters; "
               "the gradient scale it does not state is c_g = 1e-6 for reaching, the module's 1 for lane following; "
               "lane following steers by the ratio (a_L - a_R)/(a_L + a_R) and learns from r - r_bar (25 s) with "
               "the clip 10 (docs/research-notes.md, note 11); against its own random/",
    "as_stated": "ablation: the paper as stated: the module's c_g = 1 on reaching too (synapse.c_g=1); lane "
                 "following steers by the difference a_L - a_R at the paper's boundaries, learns from r itself, "
                 "clip 40 (decoder.mode=difference synapse.baseline_tau=0 synapse.max_param_change=40)",
    "baseline": "ablation: a reward baseline, r - r_bar, r_bar the running mean over 25 s (synapse.baseline_tau=25), "
                "c_g = 1; reaching's reward also normalised by its running mean over 750 s; lane following on the "
                "paper's decoder (the difference) and clip",
    "small_gradient": "ablation: c_g = 1e-4 on both tasks (synapse.c_g=0.0001), where |c_g g| meets the prior's pull; "
                      "lane following on the paper's decoder (the difference)",
}


def sweeps_in(folder: str | Path) -> list[Path]:
    """The collected sweeps (folders with a `sweep.parquet`) directly under `folder`, sorted."""
    return sorted(p.parent for p in Path(folder).glob(f"*/{SWEEP}"))


def arms(results: str | Path) -> list[Path]:
    """The arm folders of a results folder, those holding collected sweeps in sub-folders: the
    headline arm first, then the ablations, sorted."""
    found = [p for p in Path(results).iterdir() if p.is_dir() and sweeps_in(p)]
    return sorted(found, key=lambda p: (p.name != HEADLINE, p.name))


def reference_of(arm: str | Path, results: str | Path) -> Path | None:
    """The random policy's sweep that `arm` (a folder of `results`) is measured against: its
    own `random/`, else the one `results` shares, else the headline arm's (None: none)."""
    arm = Path(arm)
    path = _sweep_path(arm, REFERENCE, _shared(arm, results))
    return path if (path / SWEEP).exists() else None


def _sweep_path(results: Path, sweep: str, shared: list[Path]) -> Path:
    """`results/sweep`, or the first of `shared` that holds that sweep (the reference, the
    headline arm's sweeps for an ablation that lacks them)."""
    for place in [results, *shared]:
        if (place / sweep / SWEEP).exists():
            return place / sweep
    return results / sweep


def _shared(results: Path, shared: str | Path | None) -> list[Path]:
    """Where a sweep `results` lacks is read: the shared folder, then its headline arm."""
    if shared is None:
        return []
    return [Path(shared)] + ([Path(shared) / HEADLINE] if results.name != HEADLINE else [])


def compare(results: str | Path, numbers: list[PaperNumber] = KAISER2019, shared: str | Path | None = None) -> pd.DataFrame:
    """One row per paper number: the paper's value, spore-kit's mean, s.e.m., n, per-seed
    values, the target and whether it is met (None where there is no target or no data), and
    for a `paired` number the signed-rank p and the number of seeds paired (NaN, 0 otherwise).
    A sweep `results` lacks is read from `shared` if given (the random reference), then from
    its headline arm (an ablation of one task)."""
    results = Path(results)
    sweeps: dict[str, pd.DataFrame | None] = {}
    places: dict[str, Path] = {}
    per_seed: dict[str, pd.Series] = {}
    rows = []
    for number in numbers:
        if number.sweep not in sweeps:
            path = _sweep_path(results, number.sweep, _shared(results, shared))
            places[number.sweep] = path
            sweeps[number.sweep] = load_sweep(path) if (path / SWEEP).exists() else None
        sweep = sweeps[number.sweep]
        per_job = measure(sweep, number, places[number.sweep]) if sweep is not None else pd.Series(dtype=float)
        if len(per_job):
            per_seed[number.label] = per_job.rename(index=sweep.groupby("job").seed.first())
        mean, sem, n = mean_sem(per_job)
        rows.append({"quantity": number.label, "paper": number.paper, "mean": mean, "sem": sem, "n": n,
                     "median": float(per_job.median()) if number.heavy and len(per_job) else float("nan"),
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


def seed_speeds(results: str | Path, conditions: list[Speed] = SPEEDS,
                shared: str | Path | None = None) -> list[learning_speed.SeedSpeed | None]:  # fmt: skip
    """Per condition of `conditions`: its `learning_speed.SeedSpeed` over the arm's seeds
    (None where the arm has no such runs)."""
    results = Path(results)
    out, sweeps = [], {}
    for speed in conditions:
        path = _sweep_path(results, speed.sweep, _shared(results, shared))
        if path not in sweeps:  # each sweep read once
            sweeps[path] = load_sweep(path) if (path / SWEEP).exists() else None
        picked = _condition_rows(sweeps[path], speed.task, speed.condition) if sweeps[path] is not None else []
        out.append(learning_speed.of_task(picked, task_declaration(speed.task)) if len(picked) else None)
    return out


def speeds(results: str | Path, conditions: list[Speed] = SPEEDS, shared: str | Path | None = None) -> list[dict]:
    """Per condition of `conditions`: its task's criterion, what the paper implies, and per
    seed the first time it was met and whether the last hour keeps it
    (`learning_speed.summary` cells; "no data" where the arm has no such runs)."""
    empty = {"met": "no data", "median_h": "", "kept": "", "per_seed_h": ""}
    return [{"condition": speed.label, "criterion": learning_speed.criterion_text(task_declaration(speed.task)),
             "paper": speed.paper, **(learning_speed.summary(got) if got is not None else empty)}
            for speed, got in zip(conditions, seed_speeds(results, conditions, shared))]  # fmt: skip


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


def overview(tables: dict[str, pd.DataFrame], keeps: dict[str, list] | None = None) -> str:
    """The targets at a glance, a Markdown table: one row per number with a target that
    some arm measured, one column per arm (`compare`'s tables by arm name): mean +- s.e.m. (n),
    whether it is met and its seed-paired p; then per condition of `KEEPS` the share of seeds
    that keep its criterion through the last hour with its 95% bootstrap interval (`keeps`:
    `seed_speeds(arm, KEEPS)` by arm), against `KEEP_SHARE`; a last row counts each arm's
    targets met of those it measured."""
    names = list(tables)
    first = tables[names[0]]
    scored = [i for i in range(len(first)) if any(t.met.iloc[i] is not None for t in tables.values())]
    lines = ["| quantity | paper | target | " + " | ".join(f"`{a}/`" for a in names) + " |",
             "|---|---|---|" + "---|" * len(names)]
    met = {name: [table.met.iloc[i] for i in scored] for name, table in tables.items()}
    for i in scored:
        cells = []
        for table in tables.values():
            d = table.iloc[i]
            paired = f", paired p = {d['paired_p']:.2g}" if d["pairs"] else ""
            cells.append(_measured(d) if d["n"] == 0 else f"{_measured(d)} {_verdict(d['met'])}{paired}")
        lines.append(f"| {first.quantity.iloc[i]} | {first.paper.iloc[i]} | {first.target.iloc[i]} | " + " | ".join(cells) + " |")
    for k, speed in enumerate(KEEPS if keeps else []):
        cells = []
        for name in names:
            got = keeps[name][k]
            if got is None:
                cells.append("no data")
                continue
            lo, hi = got.share_kept_interval()
            met[name].append(got.share_kept() >= KEEP_SHARE)
            cells.append(f"{got.share_kept():.0%} [{lo:.0%}, {hi:.0%}] ({int(got.kept.sum())} of {got.n}) "
                         f"{_verdict(met[name][-1])}")
        criterion = learning_speed.criterion_text(task_declaration(speed.task))
        lines.append(f"| {speed.label}: seeds that keep {criterion} through the last hour, 95% bootstrap | "
                     f"{speed.paper} | >= {KEEP_SHARE:.0%} of seeds | " + " | ".join(cells) + " |")
    counts = [f"{sum(v is True for v in met[name])} of {sum(v is not None for v in met[name])}" for name in names]
    lines.append("| targets met | | | " + " | ".join(counts) + " |")
    return "\n".join(lines) + "\n"


def _measured(d) -> str:
    """A row's "mean +- s.e.m. (n)", its median after it for a heavy-tailed row, or "no data"."""
    if d["n"] == 0:
        return "no data"
    median = f", median {_number(d['median'])}" if d["median"] == d["median"] else ""
    return f"{_number(d['mean'])} +- {_number(d['sem'])} ({d['n']}){median}"


def _verdict(met: bool | None) -> str:
    return {True: "yes", False: "**no**", None: ""}[met]


def _number(value: float) -> str:
    """3 significant digits, without exponents for counts in the thousands."""
    return f"{value:.0f}" if abs(value) >= 100 else f"{value:.3g}"
