"""The bench's tuning protocol: every rule that learns w gets the same budget per task, one round
of successive halving over its learning rate on 2 tuning seeds (100, 101, which no evaluation uses):

1. screen: every rate of a grid of decades, 1000 s per job, scored over the last half;
   where the best rate sits at an edge of the grid, the grid extends 2 decades past it (once);
2. final: the 2 best rates of the screen, 3600 s per job (the leaderboard's duration), scored over
   the last quarter. The chosen rate is the best final median (ties: the smaller rate).

A job's score is its level against its own seed's initial network, frozen (`policy=random`, the
same seed, 3600 s, over the same window): log10(level / frozen level), and a rate's score is the
median over the seeds. Seeds differ in how well their initial network does (on lane following
one tuning seed's drives 11 s per episode, the other's 28 s), so unpaired levels would rank
rates by how little they change the better seed's network, not by what they learn.

    python experiments/tune_rules.py run --task reaching            # the sweeps, one per rule and stage
    python experiments/tune_rules.py summary --task reaching --out results/rules/tuning
    python experiments/tune_rules.py presets --task reaching   # conf/synapse/bench/reaching/<rule>.yaml

`run` launches `spore-kit -m`: the frozen networks into `<root>/<task>/frozen`, then per rule and
stage into `<root>/<task>/<rule>/{screen,final}` (jobs that finished are skipped when it is run
again). `summary` collects them and writes `<out>/<task>.md`: per rule and rate, each seed's level
(the task's performance metric, per episode where it is one) and the median score in both stages,
the chosen rate marked; and `<out>/<task>.csv`, one row per job (rule, stage, rate, seed, level,
frozen, score, chosen). A rule's
learning-rate key is its `rate_key` (`DirectWeights`). The budget is the same for every rule:
8 x 2 x 1000 s + 2 x 2 x 3600 s = 8.9 simulated hours (11.1 where the grid extends).
"""

from __future__ import annotations

import argparse
import functools
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from spore_kit.registry import import_all, registered
from spore_kit.results import job_means, load_sweep
from spore_kit.results.collect import collect_into
from spore_kit.results.files import SWEEP
from spore_kit.runtime.tables import write_text

RULES = ("rstdp", "mstdp", "mstdpet", "rmax", "eh")
SEEDS = (100, 101)
STAGES = {"screen": (1000.0, 0.5), "final": (3600.0, 0.25)}  # stage -> (duration s, scored share at the end)
FROZEN_S = max(duration for duration, _ in STAGES.values())  # the frozen networks cover every stage's window
FINALISTS = 2  # rates of the screen that go on to the final
EXTEND = 2  # decades added past a grid edge that wins the screen
TASKS = {  # task -> (its command-line overrides, the learning-rate grid: exponents of 10)
    "reaching": (["task=reaching"], range(-10, -2)),
    "lane_following": (["task=lane_following"], range(-8, 0)),
    "gym": (["task=gym"], range(-8, 0)),
}


@functools.cache
def rate_key(rule: str) -> str:
    import_all()
    return registered()["synapse"][rule].rate_key


def sweep_dir(root: Path, task: str, rule: str, stage: str) -> Path:
    return root / task / rule / stage


def frozen_dir(root: Path, task: str) -> Path:
    return root / task / "frozen"


def launch(task: str, rule: str, stage: str, rates: list[float], root: Path, n_jobs: int) -> None:
    duration = STAGES[stage][0]
    arm = [f"synapse={rule}", f"synapse.{rate_key(rule)}={','.join(repr(r) for r in rates)}"]
    sweep(task, arm, duration, sweep_dir(root, task, rule, stage), n_jobs, len(rates) * len(SEEDS))


def sweep(task: str, arm: list[str], duration: float, directory: Path, n_jobs: int, jobs: int) -> None:
    """`spore-kit -m` of `arm` on the tuning seeds into `directory`; exits if one of its `jobs` failed."""
    command = ["spore-kit", "-m", *TASKS[task][0], *arm, f"seed={','.join(map(str, SEEDS))}",
               f"duration={duration}", "progress=false", "hydra/launcher=joblib", f"hydra.launcher.n_jobs={n_jobs}",
               f"snapshot_every={duration}", f"hydra.sweep.dir={directory}"]  # fmt: skip
    print(" ".join(command), flush=True)
    status = subprocess.run(command).returncode
    problems = collect_into([directory], times=[])  # every job, the extension's included
    # a relaunched screen's base grid leaves the jobs of its extension, numbered after its own, to the extension
    ours = [p for p in problems if int(p.split(":")[0]) < jobs]
    if ours or (status and not problems):
        sys.exit(f"tune_rules: {' '.join(command)} exited {status}: {'; '.join(ours)}")


def grid(task: str, extra: range = range(0)) -> list[float]:
    return [10.0**k for k in [*TASKS[task][1], *extra]]


def best(table: pd.DataFrame, n: int) -> list[float]:
    """The `n` rates of a (rate x seed) score table with the best medians (ties: the smaller rate)."""
    median = table.median(axis=1).dropna()
    return sorted(median.sort_index().sort_values(ascending=False, kind="stable").index[:n])


def screened(task: str, rule: str, root: Path, n_jobs: int) -> pd.DataFrame:
    """The screen's (rate x seed) levels, its grid extended once past an edge that wins it."""
    exponents = TASKS[task][1]
    launch(task, rule, "screen", grid(task), root, n_jobs)
    table = score_table(task, rule, "screen", root)
    top = round(np.log10(best(table, 1)[0]))
    if top in (exponents[0], exponents[-1]):
        side = 1 if top == exponents[-1] else -1
        launch(task, rule, "screen", grid(task, range(top + side, top + side * (EXTEND + 1), side)), root, n_jobs)
        table = score_table(task, rule, "screen", root)
    return table


def run(task: str, root: Path, n_jobs: int, rules: list[str]) -> None:
    sweep(task, ["policy=random"], FROZEN_S, frozen_dir(root, task), n_jobs, len(SEEDS))
    for rule in rules:
        launch(task, rule, "final", best(screened(task, rule, root, n_jobs), FINALISTS), root, n_jobs)


def levels_of(directory: Path, window: tuple[float, float]) -> pd.DataFrame:
    """Per job of a sweep: its overrides' columns and `level`, the task's performance metric over `window`."""
    from spore_kit.reproduction import declared_task

    if not (directory / SWEEP).exists():
        collect_into([directory], times=[])
    table = load_sweep(directory)
    task = declared_task(directory, int(table.job.min()), str(table.task.iloc[0]))
    level = job_means(table, task.performance, task.per_episode.get(task.performance), window)
    return table.drop_duplicates("job").set_index("job").assign(level=level)


def window(stage: str) -> tuple[float, float]:
    end, share = STAGES[stage]
    return ((1 - share) * end, end)


def level_table(task: str, rule: str, stage: str, root: Path) -> pd.DataFrame:
    """(rate x seed) levels of a rule's stage: the performance metric over the stage's scored end."""
    jobs = levels_of(sweep_dir(root, task, rule, stage), window(stage))
    frame = pd.DataFrame({"rate": jobs[f"synapse.{rate_key(rule)}"].astype(float), "seed": jobs.seed, "level": jobs.level})
    return frame.pivot_table(index="rate", columns="seed", values="level")


def frozen_levels(task: str, stage: str, root: Path) -> pd.Series:
    """Each tuning seed's frozen initial network over the stage's scored window (seed -> level)."""
    jobs = levels_of(frozen_dir(root, task), window(stage))
    frozen = jobs.set_index("seed").level
    if (frozen <= 0).any():
        sys.exit(f"tune_rules: {frozen_dir(root, task)}: a frozen level <= 0 ({frozen.to_dict()}) gives no log ratio")
    return frozen


def scores(levels: pd.DataFrame | pd.Series, frozen) -> pd.DataFrame | pd.Series:
    """log10(level / the seed's frozen level); a level of 0 scores -inf."""
    with np.errstate(divide="ignore"):
        return np.log10(levels / frozen)


def score_table(task: str, rule: str, stage: str, root: Path) -> pd.DataFrame:
    """(rate x seed) scores of a rule's stage."""
    return scores(level_table(task, rule, stage, root), frozen_levels(task, stage, root))


def summary(task: str, root: Path, out: Path) -> str:
    frozen = {stage: frozen_levels(task, stage, root) for stage in STAGES}
    seeds = " | ".join(f"{stage} {seed}" for stage in STAGES for seed in SEEDS)
    lines = [f"# Tuning on {task}", "",
             f"Each rule's learning rate, on tuning seeds {', '.join(map(str, SEEDS))} (no evaluation uses them), "
             "in one round of successive halving: the screen runs a grid of decades for "
             f"{STAGES['screen'][0]:g} s per job, scored over the last half (a grid edge that wins it extends "
             f"the grid {EXTEND} decades); the final runs the screen's {FINALISTS} best rates for "
             f"{STAGES['final'][0]:g} s, scored over the last quarter. The level is the task's performance metric "
             "(per episode where it is one); a job's score is log10(level / its seed's frozen initial network's "
             "level over the same window), and the gain is 10^(the median score over the seeds): x1 is no "
             "change from the initial network. Chosen: the best final gain (ties: the smaller rate). Written by "
             f"`python experiments/tune_rules.py summary --task {task}`.", "",
             f"| rule | rate key | rate | {seeds} | screen gain | final gain | chosen |",
             "|---|---|---|" + "---|" * (len(STAGES) * len(SEEDS) + 3),
             "| frozen (policy=random) | | | " + " | ".join(f"{frozen[stage].get(seed, np.nan):.3g}"
                                                 for stage in STAGES for seed in SEEDS) + " | x1 | x1 | |"]  # fmt: skip
    rows = []
    for rule in RULES:
        if not sweep_dir(root, task, rule, "final").is_dir():
            continue
        levels = {stage: level_table(task, rule, stage, root) for stage in STAGES}
        score = {stage: scores(levels[stage], frozen[stage]) for stage in STAGES}
        chosen = best(score["final"], 1)[0]
        for stage in STAGES:
            long = levels[stage].stack().rename("level").reset_index()
            long["frozen"] = long.seed.map(frozen[stage])
            long["score"] = scores(long.level, long.frozen)
            rows.append(long.assign(rule=rule, stage=stage, chosen=long.rate == chosen))
        for rate in levels["screen"].index:
            cells = [f"{levels[stage].loc[rate].get(seed, np.nan):.3g}" if rate in levels[stage].index else ""
                     for stage in STAGES for seed in SEEDS]  # fmt: skip
            cells += [f"x{10 ** score[stage].median(axis=1)[rate]:.3g}" if rate in score[stage].index else ""
                      for stage in STAGES]  # fmt: skip
            lines.append(f"| {rule} | {rate_key(rule)} | {rate:g} | {' | '.join(cells)} | "
                         f"{'**yes**' if rate == chosen else ''} |")  # fmt: skip
    text = "\n".join(lines) + "\n"
    write_text(out / f"{task}.md", text)
    columns = ["rule", "stage", "rate", "seed", "level", "frozen", "score", "chosen"]
    write_text(out / f"{task}.csv", pd.concat(rows)[columns].to_csv(index=False))
    return text


def presets(task: str, out: Path, conf: Path) -> None:
    """Write each tuned rule's bench preset, conf/synapse/bench/<task>/<rule>.yaml, from `<out>/<task>.csv`."""
    levels = pd.read_csv(out / f"{task}.csv")
    final = levels[levels.stage == "final"]
    for rule, rows in final[final.chosen].groupby("rule"):
        rate, gain = float(rows.rate.iloc[0]), 10 ** float(rows.score.median())
        write_text(conf / "synapse" / "bench" / task / f"{rule}.yaml", "\n".join([
            f"# {rule} on {task}: its defaults but the learning rate {rate_key(rule)} = {rate:g}, which the tuning protocol chose",
            f"# (best final gain over each seed's frozen initial network, x{gain:.3g}, on seeds {', '.join(map(str, SEEDS))}:",
            f"# experiments/tune_rules.py, results/rules/tuning/{task}.md). Written by `python experiments/tune_rules.py presets`.",
            "defaults:", f"  - /synapse/{rule}@_here_", "  - _self_", "", f"{rate_key(rule)}: {rate!r}", ""]))  # fmt: skip


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("what", choices=["run", "summary", "presets"])
    ap.add_argument("--task", choices=sorted(TASKS), required=True)
    ap.add_argument("--root", type=Path, default=Path("multirun/tune_rules"), help="where the sweeps go")
    ap.add_argument("--out", type=Path, default=Path("results/rules/tuning"))
    ap.add_argument("--conf", type=Path, default=Path("conf"), help="where presets writes the bench presets")
    ap.add_argument("--n-jobs", type=int, default=2)
    ap.add_argument("--rules", default=",".join(RULES), help="comma-separated rules to run (default: all)")
    args = ap.parse_args(argv)
    if args.what == "run":
        run(args.task, args.root, args.n_jobs, args.rules.split(","))
    elif args.what == "summary":
        print(summary(args.task, args.root, args.out))
    else:
        presets(args.task, args.out, args.conf)
    return 0


if __name__ == "__main__":
    sys.exit(main())
