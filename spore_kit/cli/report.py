"""`spore-kit-report DIR`: the paper's figures from a collected sweep (collects it first if needed).

Per task in the sweep: `<task>_learning.png` (its performance metric, e.g. reaches per bin or
time on lane, the weak-synapse count (w < 0.07) and the active-synapse fraction: mean +- s.e.m.
over seeds, one line per condition; a per-episode metric such as time on lane, heavy-tailed,
also as every seed's curve with the median and quartiles on a log axis (linear for a metric
that takes values <= 0); with `--reference R`, the level of each condition of the collected sweep R, e.g. `policy=random,ideal`, as a grey band), `<task>_weights.png` (weight histograms over time, per condition) and, for runs
with the pixel encoder and the circular decoder, `<task>_policy.png` (the policy field at the
snapshot times of the weights figure, per condition, with its colour key); a sweep of one
such run is a trial, drawn as the paper's Fig. 6 in `<task>_trial.png` (its curve, and the
policy field at each snapshot time collected, up to 8). `performance.csv` and `performance.md`: per task
and condition, the performance metric averaged over each job's bins (a per-episode metric such
as time on lane: over its episodes, `results.job_means`), mean +- s.e.m. over jobs (the baseline
table of `policy=random,ideal` sweeps); `learning_speed.md`: per task and condition whose runs are long enough for the criterion, when each
seed first met the task's criterion and whether its last hour keeps it
(`spore_kit.learning_speed`); `against_random.md`, for a sweep of `policy` with `random`: each
condition minus the random policy of the same seed, over the whole run and its last quarter,
with the one-sided signed-rank p (`results.against_reference`); `--paired KEY=VALUE` writes the same
against that condition into `paired.md` (e.g. `sensor=dvs`: a noisy camera against the ideal one);
`--versus OTHER` writes each condition minus the same condition and seed of the collected sweep
OTHER (the same experiment on another version, machine or device) into `versus.md`, with the
two-sided signed-rank p (`results.versus_sweep`). With `--against KEY`, for a sweep
of one numeric key (a noise level, say): `<task>_against.png` (performance against KEY, with the
reference band) and `against.md`, the table and the value of KEY at which performance first
falls to half its value at the smallest KEY (`results.half_level`). Written into DIR/report/.
"""

from __future__ import annotations

import argparse
import io
import sys
from pathlib import Path

from matplotlib.figure import Figure
import numpy as np
import pandas as pd
from PIL import Image

from spore_kit import leaderboard, learning_speed, plots
from spore_kit.compose import schema_name
from spore_kit.reproduction import declared_task
from spore_kit.results import (TaskDeclaration, against_reference, conditions, half_level, job_choices, job_config,
                               load_sweep, load_synapses, performance_table, reference_level, snapshot_times,
                               spread_times, versus_sweep)
from spore_kit.results.collect import collect_into
from spore_kit.results.files import JOBS, SWEEP, read_yaml
from spore_kit.cli.refuse import refusing

__all__ = ["report", "main"]


def _save(fig, path: Path, tight: bool = True) -> Path:
    """The figure as a 256-colour PNG (a third of the RGBA file's size, alike to the eye), so
    that the figures kept in results/ stay small."""
    if tight:
        fig.tight_layout()
    drawn = io.BytesIO()
    fig.savefig(drawn, format="png", dpi=110)
    Image.open(drawn).convert("RGB").quantize(256).save(path, optimize=True)
    return path


def _task_figures(directory: Path, sweep: pd.DataFrame, task: str, out: Path,
                  reference: pd.DataFrame | None = None, trial: bool = False) -> list[Path]:
    """The figures of `task`'s rows of the sweep; `trial`: the whole sweep is one run (Fig. 6)."""
    cfg = _declared(directory, sweep, task)
    performance = cfg.performance
    by = conditions(sweep)
    heavy = performance in cfg.per_episode  # per-episode lengths: a few seeds' laps make the mean
    fig = Figure(figsize=(20 if heavy else 15, 4))
    axes = list(fig.subplots(1, 4 if heavy else 3))
    plots.learning_curves(axes[0], sweep, performance, by)
    if heavy:
        plots.seed_curves(axes[1], sweep, performance, by)
        axes[1].set_title(f"{task}: {performance}, every seed, median and quartiles")
    if reference is not None and task in set(reference.task):
        levels = reference[reference.task == task]
        for i, (label, rows) in enumerate(plots.by_condition(levels, _reference_keys(levels))):
            mean, sem, n = reference_level(rows, task, performance, cfg.per_episode.get(performance))
            for ax in axes[:2 if heavy else 1]:
                plots.reference_band(ax, mean, sem, f"{label} (n={n})", shade=f"{0.25 + 0.3 * (i % 2):.2f}")
    axes[0].set_title(f"{task}: {performance}" + (", mean +- s.e.m." if heavy else ""))
    plots.learning_curves(axes[-2], sweep, "weak_synapses", by)
    axes[-2].set_title("weak synapses (w < 0.07)")
    plots.learning_curves(axes[-1], sweep, "active_fraction", by)
    axes[-1].set_title("active synapses (w > 0)")
    # one legend under the panels (the first panel's: conditions and reference levels), so
    # that long condition labels of joined sweeps do not cover the curves
    handles, labels = axes[0].get_legend_handles_labels()
    for ax in axes:
        ax.get_legend().remove()
    fig.legend(handles, labels, loc="lower center", ncol=min(len(labels), 3), fontsize="small", frameon=False)
    fig.tight_layout(rect=(0, 0.06 * ((len(labels) + 2) // 3) + 0.02, 1, 1))
    written = [_save(fig, out / f"{task}_learning.png", tight=False)]

    # the weights of the jobs with synapses (an agent policy's, e.g. policy=ppo, have none)
    found = next(((int(j), t) for j in sorted(sweep.job.unique()) if (t := snapshot_times(directory, j))), None)
    if found is None:
        return written
    first, times = found[0], spread_times(found[1])
    groups = list(plots.by_condition(load_synapses(directory, sweep, times), by))
    fig = Figure(figsize=(4.5 * len(groups), 3.8))
    axes = fig.subplots(1, len(groups), squeeze=False)
    for ax, (label, rows) in zip(axes[0], groups):
        plots.weight_histograms(ax, rows, times)
        ax.set_title(label, fontsize="medium")
    written.append(_save(fig, out / f"{task}_weights.png"))

    choices = job_choices(directory, first)
    if choices.get("encoder") == "pixel_axis" and choices.get("decoder") == "circular":
        cfg = job_config(directory, first)
        size, n_motor = cfg["task"]["resolution"], cfg["network"]["n_motor"]
        fig = Figure(figsize=(3.6 * len(times) + 1.5, 3.6 * len(groups)))
        axes = fig.subplots(len(groups), len(times), squeeze=False)
        for row, (label, rows) in zip(axes, groups):
            for ax, t in zip(row, times):
                plots.policy_field(ax, rows[rows.t_s == t], size, size, n_motor)
                ax.set_title(f"{label}\nt = {t:g} s", fontsize="medium")
        fig.tight_layout()
        plots.policy_colorbar(fig, axes)
        written.append(_save(fig, out / f"{task}_policy.png", tight=False))
        if trial:
            written.append(_save(plots.trial_of(directory, performance), out / f"{task}_trial.png", tight=False))
    return written


def _declared(directory: Path, sweep: pd.DataFrame, task: str) -> TaskDeclaration:
    """What `task`'s jobs declared (performance metric, per-episode metrics, criterion): as they
    recorded it, or for older sweeps the registered schema's (a preset names its schema)."""
    first = int(sweep[sweep.task == task].job.min())
    return declared_task(directory, first, schema_name(job_config(directory, first), "task", task))


def report(directory: str | Path, reference: str | Path | None = None, against: str | None = None,
           paired_with: str | None = None, versus: str | Path | None = None) -> list[Path]:
    """Draw every figure of the sweep in `directory` (with the level of the collected sweep
    `reference` in the learning curves), write its performance and learning-speed tables, with
    `against` its performance against that swept key, and with `paired_with` ("key=value") each
    condition against that one, seed by seed, and with `versus` (a collected sweep) each condition
    against the same one there; return the files written."""
    directory = Path(directory)
    reference_sweep = load_sweep(reference) if reference is not None else None
    if not (directory / SWEEP).exists():
        collect_into(directory)
    sweep = load_sweep(directory)
    if sweep.empty:
        raise SystemExit(f"spore-kit-report: no finished job in {directory}")
    out = directory / "report"
    out.mkdir(exist_ok=True)
    written = []
    for task, rows in sweep.groupby("task"):
        written += _task_figures(directory, rows, str(task), out, reference_sweep, trial=sweep.job.nunique() == 1)
    tasks = {str(t): _declared(directory, sweep, str(t)) for t in sweep.task.unique()}
    metric_of_task = {t: c.performance for t, c in tasks.items()}
    episodes_of_task = {t: c.per_episode.get(c.performance) for t, c in tasks.items()}
    table = performance_table(sweep, metric_of_task, episodes_of_task)
    table.to_csv(out / "performance.csv", index=False)
    text = _markdown(table)
    (out / "performance.md").write_text(text)
    print(text, end="")
    written += [out / "performance.csv", out / "performance.md"]
    comparisons = [("policy", "random", "against_random.md", "random")]  # (key, value, file, its label)
    if paired_with:
        comparisons.append((*paired_with.split("=", 1), "paired.md", paired_with))
    for key, value, name, label in comparisons:
        paired = against_reference(sweep, metric_of_task, episodes_of_task, key, value)
        if paired.empty and name == "paired.md":
            raise SystemExit(f"spore-kit-report: --paired={paired_with}: the sweep does not sweep {key} with {value} "
                             f"and the seed")  # fmt: skip
        if not paired.empty:
            text = _paired_markdown(paired, label)
            (out / name).write_text(text)
            print(text, end="")
            written.append(out / name)
    if versus is not None:
        versus_table = versus_sweep(sweep, load_sweep(versus), metric_of_task, episodes_of_task)
        if versus_table.empty:
            raise SystemExit(f"spore-kit-report: --versus={versus}: no job there has a task, condition and seed of this "
                             "sweep")  # fmt: skip
        text = _versus_markdown(versus_table, str(versus))
        (out / "versus.md").write_text(text)
        print(text, end="")
        written.append(out / "versus.md")
    if against is not None:
        written += _against(table, against, tasks, reference_sweep, out)
    speed = _speeds(sweep, tasks)
    if speed:
        (out / "learning_speed.md").write_text(speed)
        print(speed, end="")
        written.append(out / "learning_speed.md")
    if "rule" in sweep.columns:  # a sweep of +experiment=rules/leaderboard
        written += _leaderboard(directory, sweep, tasks, out)
    return written


def _leaderboard(directory: Path, sweep: pd.DataFrame, tasks: dict[str, type], out: Path) -> list[Path]:
    """`leaderboard.md` and `leaderboard.png` (`spore_kit.leaderboard`), wall times from `jobs.yaml`."""
    records = read_yaml(directory / JOBS) or {}
    wall = {int(j): r["timing"]["build_s"] + r["timing"]["run_s"] for j, r in records.items() if "timing" in r}
    table = leaderboard.leaderboard(sweep, tasks, wall)
    text = leaderboard.markdown(table, tasks)
    (out / "leaderboard.md").write_text(text)
    print(text, end="")
    fig = Figure(figsize=(5.5 * table.task.nunique(), 0.4 * table.rule.nunique() + 1.5))
    for ax, (task, rows) in zip(np.atleast_1d(fig.subplots(1, table.task.nunique())), table.groupby("task")):
        plots.leaderboard_bars(ax, rows, leaderboard.REFERENCE)
        ax.set_title(str(task))
    return [out / "leaderboard.md", _save(fig, out / "leaderboard.png")]


def _against(table: pd.DataFrame, key: str, tasks: dict[str, type], reference: pd.DataFrame | None,
             out: Path) -> list[Path]:
    """Per task: performance against the swept `key`, drawn, and where it falls to half."""
    swept = [c for c in table.columns if c not in ("task", "metric", "mean", "sem", "n", "per_job")]
    if swept != [key]:
        raise SystemExit(f"spore-kit-report: --against={key}: the sweep must vary only it (and the seed); "
                         f"it varies {', '.join(swept) or 'nothing'}")  # fmt: skip
    lines = [f"| task | {key} | metric | mean +- s.e.m. | n | per job |", "|---|---|---|---|---|---|"]
    notes, written = [], []
    for task, rows in table.groupby("task"):
        rows = rows.assign(**{key: rows[key].astype(float)}).sort_values(key)
        half = half_level(rows[key], rows["mean"])
        fig = Figure(figsize=(6.5, 4))
        ax = fig.subplots()
        plots.against_value(ax, rows, key, half)
        if reference is not None and task in set(reference.task):
            cfg = tasks[str(task)]
            mean, sem, n = reference_level(reference, str(task), cfg.performance, cfg.per_episode.get(cfg.performance))
            label = _reference_label(reference[reference.task == task])
            plots.reference_band(ax, mean, sem, f"{label} (n={n})")
        ax.set_title(f"{task}: {rows.metric.iloc[0]} against {key}")
        written.append(_save(fig, out / f"{task}_against.png"))
        for d in rows.to_dict("records"):
            lines.append(f"| {task} | {d[key]:g} | {d['metric']} | {d['mean']:.4g} +- {d['sem']:.2g} | {d['n']} | {d['per_job']} |")
        first = f"{rows['mean'].iloc[0]:.4g} at {key} = {rows[key].iloc[0]:g}"
        notes.append(f"- {task}: half of {first} is reached at {key} = {half:.3g}" if half is not None else
                     f"- {task}: {first}; it does not fall to half up to {key} = {rows[key].iloc[-1]:g}")  # fmt: skip
    text = "\n".join(lines + [""] + notes) + "\n"
    (out / "against.md").write_text(text)
    print(text, end="")
    return [*written, out / "against.md"]


def _reference_keys(levels: pd.DataFrame) -> list[str]:
    """The keys that name a reference sweep's conditions: its swept ones, or its policy
    ("policy=random", not "all runs")."""
    return conditions(levels) or [c for c in ("policy",) if c in levels]


def _reference_label(levels: pd.DataFrame) -> str:
    """The label of a reference sweep's one condition ("policy=random"), or "reference"."""
    labels = [label for label, _ in plots.by_condition(levels, _reference_keys(levels))]
    return labels[0] if len(labels) == 1 else "reference"


def _speeds(sweep: pd.DataFrame, tasks: dict[str, type]) -> str:
    """Per task with a criterion and condition: learning speed and reliability per seed
    (`spore_kit.learning_speed`), as Markdown; "" if no task has a criterion."""
    records = []
    for task, rows in sweep.groupby("task"):
        cfg = tasks[str(task)]
        if cfg.criterion is None or float(rows.t_s.max()) < cfg.criterion[1]:  # no run long enough to meet it
            continue
        for label, jobs in plots.by_condition(rows, conditions(sweep)):
            records.append({"condition": f"{task}: {label}", "criterion": learning_speed.criterion_text(cfg),
                            **learning_speed.summary(learning_speed.of_task(jobs, cfg))})  # fmt: skip
    return learning_speed.markdown(records) if records else ""


def _markdown(table: pd.DataFrame) -> str:
    """The performance table as Markdown: one row per task and condition."""
    keys = [c for c in table.columns if c not in ("mean", "sem", "n", "per_job")]
    lines = ["| " + " | ".join(keys + ["mean +- s.e.m.", "n", "per job"]) + " |", "|" + "---|" * (len(keys) + 3)]
    for d in table.to_dict("records"):
        # a key one of the joined sweeps did not set is that sweep's preset value
        cells = ["default" if pd.isna(d[k]) else str(d[k]) for k in keys]
        lines.append("| " + " | ".join(cells + [f"{d['mean']:.3g} +- {d['sem']:.2g}", str(d["n"]), d["per_job"]]) + " |")
    return "\n".join(lines) + "\n"


def _paired_markdown(table: pd.DataFrame, reference: str) -> str:
    """The seed-paired comparison with the `reference` condition (e.g. "policy=random") as Markdown."""
    lines = [f"| task | condition | metric | pairs | minus {reference}, whole run | p | minus {reference}, last quarter | p |",
             "|---|---|---|---|---|---|---|---|"]
    for d in table.to_dict("records"):
        lines.append(f"| {d['task']} | {d['condition']} | {d['metric']} | {d['pairs']} | {d['difference, all']:.3g} "
                     f"| {d['p, all']:.2g} | {d['difference, last quarter']:.3g} | {d['p, last quarter']:.2g} |")  # fmt: skip
    return "\n".join(lines) + "\n"


def _versus_markdown(table: pd.DataFrame, other: str) -> str:
    """The seed-paired comparison with the same conditions of the sweep `other` as Markdown."""
    lines = [f"Each job minus the job of the same task, condition and seed in `{other}`; p: two-sided signed-rank.", "",
             "| task | condition | metric | pairs | here, whole run | there | difference | p "
             "| here, last quarter | there | difference | p |", "|---|---|---|---|---|---|---|---|---|---|---|---|"]  # fmt: skip
    for d in table.to_dict("records"):
        cells = [f"{d[f'{c}, {w}']:.3g}" if c != "p" else f"{d[f'p, {w}']:.2g}"
                 for w in ("all", "last quarter") for c in ("this", "other", "difference", "p")]  # fmt: skip
        lines.append(f"| {d['task']} | {d['condition']} | {d['metric']} | {d['pairs']} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="spore-kit-report", description=__doc__.splitlines()[0])
    ap.add_argument("directory", help="a multirun directory (multirun/<date>/<time>)")
    ap.add_argument("--reference", metavar="DIR", help="a collected sweep whose level (e.g. policy=random) "
                                                       "is drawn in the learning curves")
    ap.add_argument("--against", metavar="KEY", help="the sweep's one swept numeric key (e.g. "
                                                     "sensor.noise.shot_rate_hz): performance against it, and where "
                                                     "it falls to half")  # fmt: skip
    ap.add_argument("--paired", metavar="KEY=VALUE", help="each condition minus KEY=VALUE (e.g. sensor=dvs), seed "
                                                          "by seed, with the signed-rank p, in paired.md")  # fmt: skip
    ap.add_argument("--versus", metavar="OTHER", help="a collected sweep of the same experiment (another version, "
                                                      "machine or device): each condition minus its own there, seed "
                                                      "by seed, with the two-sided signed-rank p, in versus.md")  # fmt: skip
    args = ap.parse_args(argv)
    if args.versus is not None and not (Path(args.versus) / SWEEP).exists():
        ap.error(f"--versus={args.versus}: no sweep.parquet there (run spore-kit-collect on it first)")
    if args.paired is not None and "=" not in args.paired:
        ap.error(f"--paired={args.paired}: must be KEY=VALUE, e.g. sensor=dvs")
    if args.reference is not None and not (Path(args.reference) / SWEEP).exists():
        ap.error(f"--reference={args.reference}: no sweep.parquet there (run spore-kit-collect on it first)")
    def work() -> int:
        for path in report(args.directory, args.reference, args.against, args.paired, args.versus):
            print(f"spore-kit-report: {path}")
        return 0

    return refusing(ap.prog, work)


if __name__ == "__main__":
    sys.exit(main())
