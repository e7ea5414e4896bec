"""Whether N jobs simulated as one network of N copies would pay: the network's throughput per
core with N block-diagonal copies (each copy's inputs connect to its own motor neurons only)
against one copy, per task, in one run, with the environment's time per copy beside it.

A batch of jobs in one process shares the network's per-step fixed work (one code object per
group and step for N copies) but holds N copies' synapse state. The figures say which wins:
copy-seconds simulated per wall second for N = 1, 2, 4, 8 (median of `--repeats` runs of the
standalone binary, inputs pre-drawn at 20 Hz), the synapse state of one copy against the
core's L2 cache, and the closed loop per copy that a batch would reach with its environments
stepped one after the other (network time per copy at N plus the environment's, from
`closed_loop.environment_parts`), and the ceiling of a batch whose environments share all
their Python work: network time per copy at N plus only the environment's compiled calls
(rendering, physics, DVS and encoder kernels: `closed_loop.KERNELS`), which every copy still
makes. Both against one job alone (N = 1, its whole environment).

    python benchmarks/network_copies.py                       # 120 simulated s per run
    python benchmarks/network_copies.py --tasks reaching --copies 1,2 --seconds 30
"""

from __future__ import annotations

import argparse
import dataclasses
import statistics
from pathlib import Path

from closed_loop import PARTS, compose, environment_parts, timed_network
from from_outside import machine, write_table


def l2_bytes() -> int | None:
    """One core's L2 cache (Linux sysfs), or None where the machine does not say."""
    for index in sorted(Path("/sys/devices/system/cpu/cpu0/cache").glob("index*")):
        if (index / "level").read_text().strip() == "2":
            size = (index / "size").read_text().strip()
            return int(size[:-1]) * {"K": 1024, "M": 1024**2}[size[-1]] if size[-1] in "KM" else int(size)
    return None


class BlockDiagonal:
    """A rule whose synapses connect input block c to motor block c only: N copies of a network."""

    def __init__(self, rule, n_input: int, n_motor: int):
        self.rule, self.n_input, self.n_motor = rule, n_input, n_motor

    def __getattr__(self, name):
        return getattr(self.rule, name)

    def build_synapses(self, *args, **kwargs):
        syn = self.rule.build_synapses(*args, **kwargs)
        condition = f"i // {self.n_input} == j // {self.n_motor}"
        syn.connect = lambda: type(syn).connect(syn, condition=condition)
        return syn


def copies_rtf(task: str, copies: int, seconds: float) -> tuple[float, int]:
    """Copy-seconds per wall second of `copies` block-diagonal copies of the task's network (the
    binary's whole run, synapse creation included), and one copy's synapse state in bytes."""
    run, groups = compose(task, [])
    n_in = groups["encoder"].build(groups["task"].frame_shape).n_neurons
    one = groups["network"]
    cfg = dataclasses.replace(one, n_motor=one.n_motor * copies, exploration=dataclasses.replace(one.exploration, enabled=False))
    rule = BlockDiagonal(groups["synapse"], n_in, one.n_motor) if copies > 1 else groups["synapse"]
    wall, made, footprint = timed_network(run, seconds, n_in * copies, cfg, rule, f"copies-{task}-{copies}")
    block = n_in * one.n_motor
    if made != copies * block:  # each copy all-to-all within its blocks, nothing across them
        raise RuntimeError(f"{copies} copies made {made} pairs, not {copies} x {block}")
    return copies * seconds / wall, footprint // copies**2  # footprint counts all n_input x n_motor pairs


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seconds", type=float, default=120.0, help="simulated seconds per copy and run")
    ap.add_argument("--tasks", nargs="+", default=["reaching", "lane_following"])
    ap.add_argument("--copies", default="1,2,4,8", help="comma-separated N")
    ap.add_argument("--repeats", type=int, default=5, help="runs per N (median and range printed)")
    ap.add_argument("--out", help="also write the table into this file")
    args = ap.parse_args(argv)
    ns = [int(n) for n in args.copies.split(",")]
    l2 = l2_bytes()
    cache = f"L2 cache {l2 / 2**20:.2f} MiB per core" if l2 else "L2 cache not reported"
    lines = [f"Measured on {machine()}, {cache}, nothing else running: {args.seconds:g} simulated s per copy and run, "
             f"{args.repeats} runs per N (`python benchmarks/network_copies.py --seconds {args.seconds:g} --repeats "
             f"{args.repeats}`).", ""]
    lines.append("| task | N | network, copy-s per wall s: median [min, max] | against N = 1 | us per control step and "
                 "copy: network + environment (its compiled calls) | closed loop per copy, environments in turn | "
                 "against N = 1 | ceiling: the environment's compiled calls only | against N = 1 |")
    lines.append("|---|---|---|---|---|---|---|---|---|")
    print("\n".join(lines), flush=True)
    for task in args.tasks:
        interval_us = compose(task, [])[0].control_dt * 1e3
        env_us = sum(environment_parts(task, min(args.seconds, 30.0))[key] for key in PARTS)
        kernel_us = environment_parts(task, min(args.seconds, 30.0), kernels=True)["kernels"]
        base = None
        for n in ns:
            runs = [copies_rtf(task, n, args.seconds) for _ in range(args.repeats)]
            rtfs = [r[0] for r in runs]
            rtf = statistics.median(rtfs)
            net_us = interval_us / rtf  # network wall time per control step and copy
            loop, ceiling = interval_us / (net_us + env_us), interval_us / (net_us + kernel_us)
            base = base or (rtf, loop)
            lines.append(f"| {task} (one copy's synapse state {runs[0][1] / 2**20:.2f} MiB) | {n} | {rtf:.0f} "
                         f"[{min(rtfs):.0f}, {max(rtfs):.0f}] | {rtf / base[0]:.2f}x | {net_us:.1f} + {env_us:.1f} "
                         f"({kernel_us:.1f}) | {loop:.0f}x | {loop / base[1]:.2f}x | {ceiling:.0f}x | "
                         f"{ceiling / base[1]:.2f}x |")  # fmt: skip
            print(lines[-1], flush=True)
    write_table(args.out, lines)


if __name__ == "__main__":
    main()
