"""Per-step cost of the SPORE network alone (no environment), against a static-synapse baseline.

Both networks are the same size (inputs -> motor, synapses per pair), driven by the same
Poisson input written at the control rate, timed in the same process. Prints simulated
seconds per wall second (real-time factor), microseconds per 1 ms step, and the ratio.

    python benchmarks/network_step.py                 # 288 -> 8 x 10 (reaching), 20 s
    python benchmarks/network_step.py --inputs 64 --per-pair 1 --seconds 60   # lane size
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from brian2 import Network, Synapses, defaultclock, ms, network_operation, second

from spore_kit import backend
from spore_kit.buffers import ring_buffer_function
from spore_kit.network import FeedforwardNetwork, SporeNetwork
from spore_kit.neurons.poisson_dbl_exp import PoissonDblExp
from spore_kit.neurons.spike_source import spike_source
from spore_kit.rules.spore import SporeRule

MOTOR = PoissonDblExp(dead_time=5.0, with_reset=False, I_e=-3.0, c_2=1.0, c_3=1.0, target_rate=5.0, target_adaptation_speed=0.1)


def _drive(counts: np.ndarray, rate_hz: float, rng: np.random.Generator):
    @network_operation(dt=counts.shape[0] * ms, when="start", order=-1)
    def drive():
        counts[:] = rng.poisson(rate_hz * 1e-3, size=counts.shape)

    return drive


def _time(net: Network, seconds: float) -> tuple[float, float]:
    t0 = time.perf_counter()
    net.run(0 * ms, namespace={})
    build = time.perf_counter() - t0
    t0 = time.perf_counter()
    net.run(seconds * second, namespace={})
    return build, time.perf_counter() - t0


def spore(n_in: int, per_pair: int, seconds: float, rate_hz: float, seed: int) -> tuple[float, float]:
    rng = np.random.default_rng(seed)
    net = SporeNetwork(n_in, FeedforwardNetwork(synapses_per_pair=per_pair, motor=MOTOR), SporeRule(beta=1e-7), 1.0, 10, rng)
    net.set_reward(1.0)
    net.network.add(_drive(net.counts, rate_hz, rng))
    return _time(net.network, seconds)


def static(n_in: int, per_pair: int, seconds: float, rate_hz: float, seed: int) -> tuple[float, float]:
    rng = np.random.default_rng(seed)
    counts = np.zeros((10, n_in), np.int32)
    src = spike_source(n_in, ring_buffer_function("sk_bench_counts", counts), SporeRule(), 1.0, "sk_bench_in")
    motor = MOTOR.build(8, 1.0, "sk_bench_motor")
    syn = Synapses(src, motor, "w : 1", on_pre="a_exc_post += w*n_in_pre", name="sk_bench_static")
    syn.connect(j="k for k in range(N_post)", n=per_pair)  # per-synapse static weights
    syn.w = np.exp(np.maximum(rng.normal(0.8, 0.6, len(syn)), 0) - 3)
    return _time(Network(src, motor, syn, _drive(counts, rate_hz, rng)), seconds)


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--inputs", type=int, default=288)
    ap.add_argument("--per-pair", type=int, default=10)
    ap.add_argument("--seconds", type=float, default=20.0, help="simulated seconds per network")
    ap.add_argument("--rate", type=float, default=5.0, help="Poisson rate per input neuron, Hz")
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args(argv)
    backend.configure("cython", seed=args.seed)
    defaultclock.dt = 1 * ms
    n_syn = args.inputs * 8 * args.per_pair
    print(f"network {args.inputs} -> 8 x {args.per_pair} = {n_syn} synapses, {args.seconds:g} s simulated, dt 1 ms")
    rows = {}
    for name, fn in (("static synapses (baseline)", static), ("SPORE", spore)):
        build, wall = fn(args.inputs, args.per_pair, args.seconds, args.rate, args.seed)
        rows[name] = wall
        steps = args.seconds * 1e3
        print(f"{name:28s} build {build:6.2f} s   RTF {args.seconds / wall:8.1f}x   {wall / steps * 1e6:8.1f} us/step")
    base, plastic = rows["static synapses (baseline)"], rows["SPORE"]
    print(f"SPORE / static step cost: {plastic / base:.2f}")


if __name__ == "__main__":
    main()
