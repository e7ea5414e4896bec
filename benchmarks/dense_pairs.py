"""What the nested per-step loop of the rules' synapses gives (`spore_kit.runtime.vector_loops`,
dense): each task's network alone with the loop nested over pre and post against another loop
of the same code: the plain loop over the pairs, whose neuron variables are gathered through the
index arrays (`plain`), or Brian2's own loop without spore-kit's code object (`brian2`). The two
builds alternate in one run (the order swapped every round), each timed in CPU seconds of the
standalone binary's run, so that another process or a drifting clock changes both alike; the
median per build, and the median of the per-round ratios.

    python benchmarks/dense_pairs.py                              # SPORE: plain vs nested, 120 simulated s, 12 rounds
    python benchmarks/dense_pairs.py --tasks reaching --rounds 4 --out results/performance/dense_pairs.md
    python benchmarks/dense_pairs.py --rules rstdp mstdp mstdpet rmax eh --loops brian2 nested   # the bench's presets
"""

from __future__ import annotations

import argparse
import functools
import statistics
import time

from closed_loop import compose, timed_network
from from_outside import machine, write_table

from spore_kit.rules import direct_weights, spore
from spore_kit.runtime import vector_loops


@functools.cache
def _composed(task: str, rule: str):
    """The task's composed run and groups (its preset's SPORE, or `rule` at the bench's preset
    for the task), and its network's input count (once per task and rule)."""
    run, groups = compose(task, [] if rule == "spore" else [f"synapse=bench/{task}/{rule}"])
    return run, groups, groups["encoder"].build(groups["task"].frame_shape).n_neurons


LOOPS = {"brian2": lambda dense=False: None, "plain": lambda dense=False: vector_loops.element_wise(),
         "nested": vector_loops.element_wise}  # fmt: skip
USERS = (spore, direct_weights)  # the modules whose rules choose their loop with element_wise


def network_rtf(task: str, rule: str, loop: str, seconds: float) -> float:
    """Simulated seconds per CPU second of the task's network alone with the `loop` build."""
    run, groups, n_in = _composed(task, rule)
    for module in USERS:  # the rules' choice of loop, read when their synapses are built
        module.element_wise = LOOPS[loop]
    try:
        cpu, _, _ = timed_network(run, seconds, n_in, groups["network"], groups["synapse"],
                                  f"dense-{task}-{rule}-{loop}", clock=time.process_time)  # fmt: skip
    finally:
        for module in USERS:
            module.element_wise = vector_loops.element_wise
    return seconds / cpu


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seconds", type=float, default=120.0, help="simulated seconds per run")
    ap.add_argument("--rounds", type=int, default=12, help="runs per build, alternated")
    ap.add_argument("--tasks", nargs="+", default=["reaching", "lane_following"])
    ap.add_argument("--rules", nargs="+", default=["spore"], help="spore (the task's preset) or bench rules")
    ap.add_argument("--loops", nargs=2, default=["plain", "nested"], choices=list(LOOPS), metavar="LOOP",
                    help=f"the baseline and the candidate ({', '.join(LOOPS)})")
    ap.add_argument("--out", help="also write the table into this file")
    args = ap.parse_args(argv)
    base, cand = args.loops
    rules = " ".join(args.rules)
    lines = [f"Measured on {machine()}: the network alone, {args.seconds:g} simulated s per run, {args.rounds} runs "
             f"per build alternated, CPU seconds of the binary's run (`python benchmarks/dense_pairs.py --seconds "
             f"{args.seconds:g} --rounds {args.rounds} --rules {rules} --loops {base} {cand}`).", "",
             f"| rule | task | {base} loop, simulated s per CPU s: median [min, max] | {cand} loop | {cand} / {base}: "
             "median of the rounds [min, max] |", "|---|---|---|---|---|"]  # fmt: skip
    print("\n".join(lines), flush=True)
    for rule in args.rules:
        for task in args.tasks:
            for loop in (base, cand):  # compile both before timing
                network_rtf(task, rule, loop, 1.0)
            rtf = {base: [], cand: []}
            for r in range(args.rounds):
                for loop in ((base, cand) if r % 2 else (cand, base)):
                    rtf[loop].append(network_rtf(task, rule, loop, args.seconds))
            ratios = [c / b for c, b in zip(rtf[cand], rtf[base])]
            cells = [f"{statistics.median(v):.0f} [{min(v):.0f}, {max(v):.0f}]" for v in rtf.values()]
            lines.append(f"| {rule} | {task} | {cells[0]} | {cells[1]} | {statistics.median(ratios):.2f}x "
                         f"[{min(ratios):.2f}, {max(ratios):.2f}] |")  # fmt: skip
            print(lines[-1], flush=True)
    write_table(args.out, lines)


if __name__ == "__main__":
    main()
