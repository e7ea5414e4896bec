"""`spore-kit-reproduce RESULTS`: the paper's figures and side-by-side table from collected sweeps.

RESULTS holds one folder per arm (`presets/`, the headline: what the task presets run; the
ablations, e.g. `as_stated/`, `baseline/`, each with the sweeps `reaching/`,
`lane_following/`, ...; `spore-kit-collect` output: sweep.parquet, snapshots.parquet,
jobs.yaml). Each arm is measured against the random policy of the settings it ran: its own
`random/` sweep, else RESULTS' `random/`, else the headline's (`reproduction.reference_of`).
Every sweep but a reference gets `spore-kit-report`'s figures with its random policy's level
drawn in; `RESULTS/comparison.md` sets each number of Kaiser et al. 2019 beside each arm's
(`spore_kit.reproduction`), and each arm's learning speed and reliability per seed. Without
--run nothing is simulated: this redraws from the tables.

With --run, the paper's experiments (conf/experiment/kaiser2019/) run first into RESULTS'
`presets/` (its `random/` too), each a `spore-kit -m +experiment=...` sweep with the OVERRIDES
given (the launcher: hydra/launcher=joblib, the default where installed, or slurm); jobs
already done there are skipped, so an interrupted reproduction resumes. --quick runs 2 seeds
for 30 min each and leaves out the 13 h run: the whole pipeline in minutes.
"""

from __future__ import annotations

import argparse
import importlib.util
import re
import subprocess
import sys
from pathlib import Path

from matplotlib.figure import Figure

from spore_kit import learning_speed, plots
from spore_kit.reproduction import (ARMS, HEADLINE, KAISER2019, KEEPS, REFERENCE, arms, compare, markdown, overview,
                                    reference_of, seed_speeds, speeds, sweeps_in, task_declaration)
from spore_kit.results import load_sweep, reference_level
from spore_kit.results.files import SWEEP
from spore_kit.cli.refuse import refusing
from spore_kit.cli.report import _save, report

__all__ = ["EXPERIMENTS", "QUICK", "headline", "reproduce", "run", "main"]

# (experiment preset, its sweep's folder in RESULTS), in the order they run
EXPERIMENTS = [
    ("kaiser2019/random_policy", f"{HEADLINE}/{REFERENCE}"),
    ("kaiser2019/reaching_priors", f"{HEADLINE}/reaching"),
    ("kaiser2019/lane_annealing", f"{HEADLINE}/lane_following"),
    ("kaiser2019/reaching_prior_13h", f"{HEADLINE}/reaching_13h"),
]
QUICK = ["seed=0,1", "duration=1800"]  # and no 13 h run: every stage of the pipeline in minutes


def _launcher(overrides: list[str]) -> list[str]:
    """The user's launcher, or joblib's parallel one where it is installed."""
    if any(o.startswith("hydra/launcher=") for o in overrides):
        return []
    return ["hydra/launcher=joblib"] if importlib.util.find_spec("hydra_plugins.hydra_joblib_launcher") else []


def run(results: str | Path, quick: bool = False, overrides: list[str] = ()) -> int:
    """Run every experiment of `EXPERIMENTS` into `results` (`QUICK` sizes first, then
    `overrides`: the later wins); return the number of sweeps with a failed or missing job."""
    results = Path(results).resolve()
    overrides = list(overrides)
    failed = 0
    for preset, folder in EXPERIMENTS:
        if quick and preset.endswith("_13h"):
            continue
        # -P: the installed spore_kit, not a source tree in the working directory (its kernels may be uncompiled)
        command = [sys.executable, "-P", "-m", "spore_kit.cli.main", "-m", f"+experiment={preset}",
                   f"hydra.sweep.dir={results / folder}", *_launcher(overrides), *(QUICK if quick else []), *overrides]
        print(f"spore-kit-reproduce: {preset} -> {results / folder}", flush=True)
        failed += subprocess.run(command).returncode != 0
    return failed


def headline(results: Path) -> Path | None:
    """`headline.png`: the headline arm's learning curves per task (reaching: mean +- s.e.m.;
    lane following, heavy-tailed: every seed and the median) with the paper's levels (stars at
    the end of the window the paper reads them in) and the random policy's band."""
    tasks = [t for t in ("reaching", "lane_following") if (results / HEADLINE / t / SWEEP).exists()]
    if not tasks:
        return None
    place = reference_of(results / HEADLINE, results)
    reference = load_sweep(place) if place is not None else None
    fig = Figure(figsize=(6.5 * len(tasks), 4.2))
    for ax, task in zip(fig.subplots(1, len(tasks), squeeze=False)[0], tasks):
        cfg = task_declaration(task)
        metric, episodes = cfg.performance, cfg.per_episode.get(cfg.performance)
        sweep = load_sweep(results / HEADLINE / task)
        (plots.seed_curves if episodes else plots.learning_curves)(ax, sweep, metric)
        if reference is not None and task in set(reference.task):
            mean, sem, n = reference_level(reference[reference.task == task], task, metric, episodes)
            plots.reference_band(ax, mean, sem, f"random policy (n={n})")
        for number in KAISER2019:
            if number.sweep == task and number.metric == metric and re.match(r"~\d", number.paper):
                level = float(number.paper.lstrip("~"))
                ax.plot(number.window[1], level, marker="*", ms=13, color="k", ls="none")
                ax.annotate(f"paper, {number.label.split(': ')[0].split(', ', 1)[1]}: {number.paper}",
                            (number.window[1], level), xytext=(-6, 4), textcoords="offset points", ha="right",
                            fontsize="small")
        ax.set_title(f"{task}: spore-kit's presets beside the paper (stars)")
        ax.legend(fontsize="small", loc="upper left")
    return _save(fig, results / "headline.png")


def reproduce(results: str | Path) -> list[Path]:
    """Draw every arm's sweeps' figures in `results` and write `comparison.md`; return the files."""
    results = Path(results)
    written = []
    for shared in sweeps_in(results):
        written += report(shared)  # the reference's own figures and performance table
    tables, keeps, sections = {}, {}, []
    for arm in arms(results):
        reference = reference_of(arm, results)
        for sweep in sweeps_in(arm):
            written += report(sweep, None if sweep == reference else reference)
        tables[arm.name] = compare(arm, shared=results)
        keeps[arm.name] = seed_speeds(arm, KEEPS, shared=results)
        sections.append(f"## `{arm.name}/`: {ARMS.get(arm.name, arm.name)}\n\n{markdown(tables[arm.name])}\n"
                        f"Learning speed and reliability per seed (`spore_kit.learning_speed`):\n\n"
                        f"{learning_speed.markdown(speeds(arm, shared=results))}")
    glance = overview(tables, keeps) if tables else ""
    print(glance, end="")
    (results / "comparison.md").write_text(
        "# Kaiser et al. 2019 beside spore-kit\n\nWritten by `spore-kit-reproduce " + results.name + "` from the "
        "collected sweeps in this folder, one table per arm, each against the random policy of its settings (its own `"
        + REFERENCE + "/` or the shared one); `"
        + HEADLINE + "/` is what the task presets run (`spore-kit-reproduce --run`, conf/experiment/kaiser2019/), "
        "the other arms are ablations, whose commands are in `reproduce.md`. A seed-paired p is the exact one-sided "
        "Wilcoxon signed-rank p that a row exceeds the row its target compares it with, seed n against seed n (seed "
        "n's random policy is seed n's initial network, frozen; annealing on and off start from the same network)."
        "\n\n## The targets at a glance\n\n" + glance + "\n" + "\n".join(sections))
    figure = headline(results)
    return written + [results / "comparison.md"] + ([figure] if figure else [])


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="spore-kit-reproduce", description=__doc__.splitlines()[0],
                                 epilog="e.g. spore-kit-reproduce my_reproduction --run --quick")
    ap.add_argument("results", help="a folder of collected sweeps, e.g. results/kaiser2019 (with --run: made)")
    ap.add_argument("--run", action="store_true", help="run the paper's experiments into RESULTS first")
    ap.add_argument("--quick", action="store_true", help="with --run: 2 seeds x 30 min, no 13 h run (minutes)")
    ap.add_argument("overrides", nargs="*", metavar="OVERRIDE",
                    help="with --run: passed to every sweep, e.g. hydra/launcher=slurm or seed=0,1,2")
    args = ap.parse_intermixed_args(argv)  # OVERRIDEs after the flags too
    if (args.quick or args.overrides) and not args.run:
        ap.error("--quick and OVERRIDEs go with --run")
    failed = run(args.results, args.quick, args.overrides) if args.run else 0
    if not Path(args.results).is_dir():
        ap.error(f"results={args.results}: no such folder")
    def draw() -> int:
        for path in reproduce(args.results):
            print(f"spore-kit-reproduce: {path}")
        return 0

    if refusing(ap.prog, draw):
        return 2
    if failed:
        print(f"spore-kit-reproduce: {failed} experiment(s) had failed or missing jobs (above)", file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
