"""Speed of spore-kit's closed loop per task, against NEST timed in the same run.

For each task (the paper's parameters, frames and control at 100 Hz, dt 1 ms) it prints the
real-time factor (simulated s per wall s) of:
  - the closed loop (physics, rendering, DVS, encoding, network with learning, decoding),
    on the standalone and the runtime device;
  - the network alone (inputs pre-drawn, no environment, standalone);
  - the environment alone (task, DVS, encoder, decoder with random motor spikes);
and the compile time of a cold (empty cache) and a warm standalone build, and peak memory.
With `nest-simulator` installed (pip install "spore-kit[nest]"), NEST's stdp_dopamine_synapse
network of the same size (Poisson inputs, volume transmitter) is timed too, with the ratio.

    python benchmarks/closed_loop.py                      # 60 simulated s per measurement
    python benchmarks/closed_loop.py --seconds 5 --tasks lane_following,task.renderer=tiny
"""

from __future__ import annotations

import argparse
import contextlib
import functools
import importlib
import json
import os
import resource
import tempfile
import time
from pathlib import Path

import numpy as np

from spore_kit.run import Run

DEFAULT_DEVICE = Run.device  # what `spore-kit` runs without a device flag


def compose(spec: str, overrides: list[str]):
    """The packaged conf/ for `spec` ("task" or "task,key=value,...") with `overrides`."""
    from spore_kit.compose import compose as compose_overrides

    task, *extra = spec.split(",")
    return compose_overrides([f"task={task}", "progress=false", *extra, *overrides])


def closed_loop(task: str, seconds: float, device: str, cache: str | None = None) -> dict:
    """timing.json of one closed-loop run."""
    from spore_kit.experiment import run_experiment

    overrides = [f"duration={seconds}", f"metrics_bin={seconds}", f"snapshot_every={seconds}", f"device={device}"]
    if cache:
        overrides.append(f"cache_dir={cache}")
    run, groups = compose(task, overrides)
    with tempfile.TemporaryDirectory() as out:
        run_experiment(run, out_dir=out, **groups)
        return json.loads((Path(out) / "timing.json").read_text())


def timed_network(run, seconds: float, n_input: int, cfg, rule, project: str,
                  clock=time.perf_counter) -> tuple[float, int, int]:  # fmt: skip
    """Wall seconds (or `clock`'s) of the standalone binary running a network of `n_input`
    inputs, `cfg` and `rule` (at the composed `run`'s dt) for `seconds`, inputs pre-drawn for the
    whole run; and its number of Brian2 synapses (pairs) and `footprint_bytes`, read after the run."""
    import brian2
    from brian2 import Network, defaultclock, ms, second

    from spore_kit.runtime import backend, standalone
    from spore_kit.runtime.buffers import SharedArrays
    from spore_kit.network import PlasticNetwork

    steps = int(round(seconds * 1e3 / run.dt))
    shared = SharedArrays()
    try:
        with backend.use_device("standalone", str(Path.home() / ".cache" / "spore_kit" / "bench" / project)):
            brian2.seed(0)
            defaultclock.dt = run.dt * ms
            # 20 Hz per input neuron: closed-loop input rates are 1-60 Hz
            net = PlasticNetwork(n_input, cfg, rule, run.dt, steps, shared, seconds * 1e3)
            net.counts[:] = np.random.default_rng(0).poisson(20.0 * run.dt_s, net.counts.shape)
            net.set_reward(1.0)
            Network(*net.network.objects).run(seconds * second, namespace={})
            backend.build_standalone(run=False)
            t0 = clock()
            standalone.run_library(brian2.device.project_dir, environ=shared.environ())
            wall = clock() - t0
            return wall, len(net.synapses), net.footprint_bytes
    finally:
        shared.close()


def network_alone(task: str, seconds: float) -> float:
    """The task's network in the standalone binary, inputs pre-drawn for the whole run."""
    run, groups = compose(task, [])
    n_in = groups["encoder"].build(groups["task"].frame_shape).n_neurons
    wall, _, _ = timed_network(run, seconds, n_in, groups["network"], groups["synapse"], f"net-{task}")
    return seconds / wall


PARTS = ("decoder", "task", "sensor", "encoder")

# the compiled calls an environment makes each control step, per task: (module, attribute).
# A batch of N environments stepped together still makes them once per copy (or as one call
# over N copies' data); what lies outside them is Python work a batch could share.
KERNELS = {
    "lane_following": (("cv2", "warpPerspective"), ("spore_kit.sensors.dvs", "log_events"),
                       ("spore_kit.encoders.base", "bin_events")),
    "reaching": (("spore_kit.tasks.bullet", "pybullet.stepSimulation"), ("spore_kit.tasks.reaching", "render_ball"),
                 ("spore_kit.sensors.dvs", "log_events"), ("spore_kit.encoders.base", "bin_events")),
}  # fmt: skip


@contextlib.contextmanager
def timed_calls(targets):
    """Wall seconds spent inside each (module, attribute) of `targets` while the block runs:
    each is replaced by a wrapper that times it (perf_counter) and restored afterwards."""
    spent, saved = dict.fromkeys((name for _, name in targets), 0.0), []
    clock = time.perf_counter
    for module, name in targets:
        owner, _, attr = name.rpartition(".")
        holder = functools.reduce(getattr, owner.split(".") if owner else (), importlib.import_module(module))
        inner = getattr(holder, attr)

        def wrapper(*args, _inner=inner, _name=name, **kwargs):
            t0 = clock()
            try:
                return _inner(*args, **kwargs)
            finally:
                spent[_name] += clock() - t0

        saved.append((holder, attr, inner))
        setattr(holder, attr, wrapper)
    try:
        yield spent
    finally:
        for holder, attr, inner in saved:
            setattr(holder, attr, inner)


def environment_parts(task: str, seconds: float, kernels: bool = False) -> dict[str, float]:
    """CPU microseconds per control step of the decoder, the task (physics, rendering), the
    sensor and the encoder for `seconds`, motor spikes drawn at 20 Hz; and events per step.
    With `kernels`, also the wall microseconds per step inside the task's compiled calls
    (`KERNELS`, "kernels": their sum), which add their timers' cost to the parts.

    CPU time of this process (time.process_time), so that another job on the machine changes
    the figures less than it changes wall time."""
    run, groups = compose(task, [])
    env = groups["task"].build()
    try:
        rng = np.random.default_rng(0)
        camera = groups["sensor"].build()
        camera.reset(env.reset(rng), rng.spawn(1)[0])  # a noisy sensor draws from its own stream
        coder = groups["encoder"].build(env.frame_shape)
        slots = int(round(run.control_dt / run.dt))
        decoder = groups["decoder"].build(groups["network"].n_motor, run.dt_s, slots)
        counts = np.zeros((slots, coder.n_neurons), np.int32)
        interval = run.control_s
        n = int(round(seconds / interval))
        spikes = (rng.random((n, slots, groups["network"].n_motor)) < 0.02).astype(np.int32)
        total, events, clock = dict.fromkeys(PARTS, 0.0), 0, time.process_time
        with timed_calls(KERNELS[task.split(",")[0]] if kernels else ()) as inside_s:
            for step in range(n):
                t0 = clock()
                action = decoder.decode(spikes[step])
                t1 = clock()
                frame = env.step(action, interval).frame
                t2 = clock()
                ev = camera.events(frame, step * interval, (step + 1) * interval)
                t3 = clock()
                coder.encode(ev, step * interval, run.dt_s, counts)
                t4 = clock()
                for key, spent in zip(PARTS, (t1 - t0, t2 - t1, t3 - t2, t4 - t3)):
                    total[key] += spent
                events += len(ev)
        inside = {name: value / n * 1e6 for name, value in inside_s.items()}
        return {**{key: value / n * 1e6 for key, value in total.items()}, "events_per_step": events / n,
                **({**inside, "kernels": sum(inside.values())} if kernels else {})}  # fmt: skip
    finally:
        env.close()


def environment_alone(task: str, seconds: float) -> float:
    """Real-time factor of task, DVS, encoder and decoder together (`environment_parts`)."""
    parts = environment_parts(task, seconds)
    interval_us = compose(task, [])[0].control_dt * 1e3
    return interval_us / sum(parts[key] for key in PARTS)


def nest_baseline(task: str, seconds: float) -> float | None:
    """NEST's stdp_dopamine_synapse network of the task's size: one Simulate, one thread."""
    os.environ.setdefault("PYNEST_QUIET", "1")  # no banner in the benchmark's output
    try:
        import nest
    except ImportError:
        return None
    run, groups = compose(task, [])
    n_in = groups["encoder"].build(groups["task"].frame_shape).n_neurons
    net = groups["network"]
    nest.set_verbosity("M_ERROR")
    nest.ResetKernel()
    nest.SetKernelStatus({"resolution": run.dt, "local_num_threads": 1, "rng_seed": 1})
    inputs = nest.Create("poisson_generator", n_in, params={"rate": 20.0})
    relay = nest.Create("parrot_neuron", n_in)
    motor = nest.Create("iaf_psc_exp", net.n_motor)
    dopa = nest.Create("poisson_generator", 1, params={"rate": 10.0})
    dopa_relay = nest.Create("parrot_neuron", 1)
    vt = nest.Create("volume_transmitter")
    nest.Connect(inputs, relay, "one_to_one")
    nest.Connect(dopa, dopa_relay)
    nest.Connect(dopa_relay, vt)
    nest.CopyModel("stdp_dopamine_synapse", "spore_like", {"volume_transmitter": vt})
    for _ in range(net.synapses_per_pair):
        nest.Connect(relay, motor, "all_to_all", {"synapse_model": "spore_like", "weight": 1.0})
    t0 = time.perf_counter()
    nest.Simulate(seconds * 1e3)
    return seconds / (time.perf_counter() - t0)


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seconds", type=float, default=60.0, help="simulated seconds per measurement")
    ap.add_argument("--tasks", nargs="+", default=["reaching", "reaching,task.renderer=tiny", "lane_following", "lane_following,task.renderer=tiny"],
                    help='task names, optionally with overrides: "lane_following,task.renderer=tiny"')
    ap.add_argument("--skip-runtime", action="store_true", help="skip the (slower) runtime device")
    ap.add_argument("--skip-cold", action="store_true", help="skip the cold (empty cache) standalone build")
    ap.add_argument("--skip-nest", action="store_true", help="skip NEST's network (reaching's takes ~1.4 wall s per simulated s)")
    args = ap.parse_args(argv)
    for task in args.tasks:
        print(f"== {task} ({args.seconds:g} simulated s per measurement)", flush=True)
        if args.skip_cold:
            closed_loop(task, args.seconds, "standalone")  # builds or reuses the user cache's project
            warm = closed_loop(task, args.seconds, "standalone")
            print(f"  standalone compile: warm {warm['build_s']:.1f} s (cold build skipped)")
        else:
            with tempfile.TemporaryDirectory() as cold:
                first = closed_loop(task, args.seconds, "standalone", cold)
                warm = closed_loop(task, args.seconds, "standalone", cold)
            print(f"  standalone compile: cold {first['build_s']:.1f} s, warm {warm['build_s']:.1f} s")
        rtf = {"standalone": warm["rtf"]}
        if not args.skip_runtime:
            rtf["runtime"] = closed_loop(task, args.seconds, "runtime")["rtf"]
        for device in sorted(rtf, key=lambda d: d != DEFAULT_DEVICE):  # the default device's figure first
            label = f"closed loop, {device}{' (default)' if device == DEFAULT_DEVICE else ''}"
            print(f"  {label:28s} RTF {rtf[device]:8.1f}x")
        print(f"  network alone, standalone    RTF {network_alone(task, args.seconds):8.1f}x")
        print(f"  environment alone            RTF {environment_alone(task, args.seconds):8.1f}x")
        if args.skip_nest:
            continue
        nest_rtf = nest_baseline(task, args.seconds)
        if nest_rtf is None:
            print("  NEST baseline: nest-simulator not installed (pip install 'spore-kit[nest]')")
        else:
            print(f"  NEST stdp_dopamine_synapse   RTF {nest_rtf:8.1f}x   closed loop / NEST: {warm['rtf'] / nest_rtf:.1f}")
    me, kids = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    print(f"peak memory: python {me.ru_maxrss / 1024:.0f} MiB, largest child (binary, compiler) {kids.ru_maxrss / 1024:.0f} MiB")


if __name__ == "__main__":
    main()
