"""What the nested per-step loop of SPORE's synapses gives (`spore_kit.runtime.vector_loops`,
dense): each task's network alone with the loop nested over pre and post against the plain
loop over the pairs, whose neuron variables are gathered through the index arrays. The two
builds alternate in one run (the order swapped every round), each timed in CPU seconds of the
standalone binary's run, so that another process or a drifting clock changes both alike; the
median per build, and the median of the per-round ratios.

    python benchmarks/dense_pairs.py                              # 120 simulated s, 12 rounds
    python benchmarks/dense_pairs.py --tasks reaching --rounds 4 --out results/performance/dense_pairs.md
"""

from __future__ import annotations

import argparse
import functools
import statistics
import time

from closed_loop import compose, timed_network
from from_outside import machine, write_table

from spore_kit.rules import spore
from spore_kit.runtime import vector_loops


@functools.cache
def _composed(task: str):
    """The task's composed run and groups, and its network's input count (once per task)."""
    run, groups = compose(task, [])
    return run, groups, groups["encoder"].build(groups["task"].frame_shape).n_neurons


LOOPS = {"plain": lambda dense=False: vector_loops.element_wise(), "nested": vector_loops.element_wise}


def network_rtf(task: str, loop: str, seconds: float) -> float:
    """Simulated seconds per CPU second of the task's network alone with the `loop` build."""
    run, groups, n_in = _composed(task)
    spore.element_wise = LOOPS[loop]  # the rule's choice of loop, read when its synapses are built
    try:
        cpu, _, _ = timed_network(run, seconds, n_in, groups["network"], groups["synapse"], f"dense-{task}-{loop}",
                                  clock=time.process_time)  # fmt: skip
    finally:
        spore.element_wise = vector_loops.element_wise
    return seconds / cpu


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seconds", type=float, default=120.0, help="simulated seconds per run")
    ap.add_argument("--rounds", type=int, default=12, help="runs per build, alternated")
    ap.add_argument("--tasks", nargs="+", default=["reaching", "lane_following"])
    ap.add_argument("--out", help="also write the table into this file")
    args = ap.parse_args(argv)
    lines = [f"Measured on {machine()}: the network alone, {args.seconds:g} simulated s per run, {args.rounds} runs "
             f"per build alternated, CPU seconds of the binary's run (`python benchmarks/dense_pairs.py --seconds "
             f"{args.seconds:g} --rounds {args.rounds}`).", "",
             "| task | plain loop, simulated s per CPU s: median [min, max] | nested loop | nested / plain: median "
             "of the rounds [min, max] |", "|---|---|---|---|"]  # fmt: skip
    print("\n".join(lines), flush=True)
    for task in args.tasks:
        for loop in LOOPS:  # compile both before timing
            network_rtf(task, loop, 1.0)
        rtf = {loop: [] for loop in LOOPS}
        for r in range(args.rounds):
            for loop in (list(LOOPS) if r % 2 else list(LOOPS)[::-1]):
                rtf[loop].append(network_rtf(task, loop, args.seconds))
        ratios = [n / p for n, p in zip(rtf["nested"], rtf["plain"])]
        cells = [f"{statistics.median(v):.0f} [{min(v):.0f}, {max(v):.0f}]" for v in rtf.values()]
        lines.append(f"| {task} | {cells[0]} | {cells[1]} | {statistics.median(ratios):.2f}x "
                     f"[{min(ratios):.2f}, {max(ratios):.2f}] |")  # fmt: skip
        print(lines[-1], flush=True)
    write_table(args.out, lines)


if __name__ == "__main__":
    main()
