"""Wall time of the paper's whole experiment set on this machine, extrapolated from short runs.

The set is what `spore-kit-reproduce --run` runs (`spore_kit.cli.reproduce.EXPERIMENTS`): each
preset's jobs are its sweeper's parameter product, each of the preset's duration. For every
preset, `--cores` of its jobs (spread over the product) run at once, one per core as a sweep
runs them, first for 1 s and then for `--seconds`; from outside, a job's wall time is its
1 s run (start-up, warm build, tables) plus (duration - 1 s) at the real-time factor the long
runs give. The preset's wall time is its job count / cores times that. Kaiser et al. 2019's
own set (24 reaching trials, 3 priors x 8; 12 lane-following trials, annealing on and off x 6,
each 5 h) is reported beside it.

In the same run, per task: the closed loop alone on one core (timing.json), the network alone,
the environment alone and NEST's stdp_dopamine_synapse network of the same size
(`closed_loop.py`), and the closed loop's ratio to NEST.

    python benchmarks/experiment_set.py                  # 300 s runs, 2 cores
    python benchmarks/experiment_set.py --seconds 60 --nest-seconds 5
    python benchmarks/experiment_set.py --list           # the set's jobs, nothing measured
    python benchmarks/experiment_set.py --out results/performance/experiment_set.md   # the performance page's tables

Run it with nothing else on the machine: it loads every core.
"""

from __future__ import annotations

import argparse
import importlib.resources
import itertools
from concurrent.futures import ThreadPoolExecutor

import yaml
from hydra.core.override_parser.overrides_parser import OverridesParser

from closed_loop import closed_loop, environment_alone, network_alone, nest_baseline
from from_outside import machine, wall_s, write_table
from spore_kit.cli.reproduce import EXPERIMENTS

PAPER = {"kaiser2019/reaching_priors": 24, "kaiser2019/lane_annealing": 12}  # trials of 5 h in the paper


def preset_jobs(preset: str) -> tuple[list[list[str]], float, str]:
    """The job overrides of an experiment preset's sweep, its duration (s) and its task."""
    text = (importlib.resources.files("spore_kit_conf") / "experiment" / f"{preset}.yaml").read_text()
    conf = yaml.safe_load(text)
    params = conf["hydra"]["sweeper"]["params"]
    swept = OverridesParser.create().parse_overrides([f"{k}={v}" for k, v in params.items()])
    axes = [[f"{o.key_or_group}={v}" for v in o.sweep_string_iterator()] for o in swept]
    task = next((d["override /task"] for d in conf.get("defaults", []) if isinstance(d, dict) and "override /task" in d), None)
    return [list(job) for job in itertools.product(*axes)], float(conf["duration"]), task


def at_once(jobs: list[list[str]], seconds: float) -> float:
    """Mean wall time of `jobs` run at the same time, one process each."""
    with ThreadPoolExecutor(len(jobs)) as pool:
        walls = [wall for wall, _ in pool.map(lambda job: wall_s(job, seconds), jobs)]
    return sum(walls) / len(walls)


def measure(preset: str, cores: int, seconds: float) -> dict:
    """Per-job start-up and real-time factor of `cores` of the preset's jobs at once."""
    jobs, duration, task = preset_jobs(preset)
    picked = [[f"+experiment={preset}", *jobs[i * len(jobs) // cores]] for i in range(cores)]
    for job in picked:
        wall_s(job, 1.0)  # compile into the cache
    short = at_once(picked, 1.0)
    long = at_once(picked, seconds)
    rtf = (seconds - 1.0) / (long - short)
    return {"preset": preset, "task": task, "jobs": len(jobs), "duration": duration, "startup": short, "rtf": rtf,
            "job_wall": job_wall(short, rtf, duration)}  # fmt: skip


def job_wall(startup_s: float, rtf: float, duration_s: float) -> float:
    """A job's wall time from outside: its 1 s run, then the rest at `rtf`."""
    return startup_s + (duration_s - 1.0) / rtf


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seconds", type=float, default=300.0, help="simulated seconds of each long run")
    ap.add_argument("--cores", type=int, default=2, help="jobs at once, as a sweep on this many cores")
    ap.add_argument("--loop-seconds", type=float, default=120.0, help="simulated s of the per-task measurements")
    ap.add_argument("--nest-seconds", type=float, default=10.0, help="simulated s of NEST's network (reaching's: ~1.4 wall s each)")
    ap.add_argument("--list", action="store_true", help="print the set's presets, jobs and simulated hours; measure nothing")
    ap.add_argument("--out", help="also write the figures as Markdown tables into this file")
    args = ap.parse_args(argv)
    if args.list:
        for preset, _ in EXPERIMENTS:
            jobs, duration, _ = preset_jobs(preset)
            print(f"{preset} {len(jobs)} jobs of {duration:g} s = {len(jobs) * duration / 3600:g} simulated h")
        return

    rows = [measure(preset, args.cores, args.seconds) for preset, _ in EXPERIMENTS]
    print(f"== the experiment set, {args.cores} jobs at once ({args.seconds:g} s runs, extrapolated)")
    print(f"  {'preset':36s} {'jobs':>4s} {'sim h':>7s} {'rtf/job':>8s} {'start s':>8s} {'wall h':>7s}")
    for r in rows:
        r["wall"] = r["jobs"] / args.cores * r["job_wall"]  # the sweep keeps every core busy
        print(f"  {r['preset']:36s} {r['jobs']:4d} {r['jobs'] * r['duration'] / 3600:7.1f} {r['rtf']:7.1f}x "
              f"{r['startup']:8.1f} {r['wall'] / 3600:7.2f}")  # fmt: skip
    sim_h = sum(r["jobs"] * r["duration"] for r in rows) / 3600
    wall_h = sum(r["wall"] for r in rows) / 3600
    print(f"  {'spore-kit-reproduce --run':36s} {sum(r['jobs'] for r in rows):4d} {sim_h:7.1f} {'':8s} {'':8s} {wall_h:7.2f}")
    by_preset = {r["preset"]: r for r in rows}
    paper_sim = sum(n * by_preset[p]["duration"] for p, n in PAPER.items()) / 3600
    paper_wall = sum(n / args.cores * by_preset[p]["job_wall"] for p, n in PAPER.items()) / 3600
    print(f"  {'Kaiser et al. 2019 (24 + 12 trials)':36s} {sum(PAPER.values()):4d} {paper_sim:7.1f} "
          f"{'':8s} {'':8s} {paper_wall:7.2f}   = {paper_sim / paper_wall / args.cores:.1f}x per core")  # fmt: skip

    md = [f"Measured on {machine()}, nothing else running (`python benchmarks/experiment_set.py --seconds "
          f"{args.seconds:g} --nest-seconds {args.nest_seconds:g}`).", "",
          f"| preset | jobs | simulated h | real-time factor per job, {args.cores} at once | start-up s per job | "
          f"wall h on {args.cores} cores |", "|---|---|---|---|---|---|"]  # fmt: skip
    md += [f"| {r['preset']} | {r['jobs']} | {r['jobs'] * r['duration'] / 3600:.0f} | {r['rtf']:.0f}x | {r['startup']:.1f} | "
           f"{r['wall'] / 3600:.2f} |" for r in rows]  # fmt: skip
    md += [f"| the whole reproduction | {sum(r['jobs'] for r in rows)} | {sim_h:.0f} | | | {wall_h:.2f} |",
           f"| Kaiser et al. 2019's trials (24 reaching, 12 lane following, 5 h each) | {sum(PAPER.values())} | "
           f"{paper_sim:.0f} | {paper_sim / paper_wall / args.cores:.0f}x per core | | {paper_wall:.2f} |", "",
           f"| one job, {args.loop_seconds:g} s | closed loop | network alone | environment alone | NEST network alone | "
           "closed loop / NEST |", "|---|---|---|---|---|---|"]  # fmt: skip
    for task in sorted({r["task"] for r in rows if r["task"]}):
        print(f"== {task}, one job ({args.loop_seconds:g} s; NEST {args.nest_seconds:g} s)", flush=True)
        closed_loop(task, 1.0, "standalone")  # builds or reuses the user cache's project
        loop = closed_loop(task, args.loop_seconds, "standalone")["rtf"]
        network, environment = network_alone(task, args.loop_seconds), environment_alone(task, args.loop_seconds)
        print(f"  closed loop                  RTF {loop:8.1f}x")
        print(f"  network alone                RTF {network:8.1f}x")
        print(f"  environment alone            RTF {environment:8.1f}x")
        nest_rtf = nest_baseline(task, args.nest_seconds)
        if nest_rtf is None:
            print("  NEST baseline: nest-simulator not installed (pip install 'spore-kit[nest]')")
        else:
            print(f"  NEST network alone           RTF {nest_rtf:8.2f}x   closed loop / NEST: {loop / nest_rtf:.1f}")
        nest = (f"{nest_rtf:.2f}x | {loop / nest_rtf:.1f}") if nest_rtf is not None else "- | -"
        md.append(f"| {task.replace('_', ' ')} | {loop:.0f}x | {network:.0f}x | {environment:.0f}x | {nest} |")
    write_table(args.out, md)


if __name__ == "__main__":
    main()
