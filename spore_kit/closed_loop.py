"""The closed loop: task -> sensor -> encoder -> network -> decoder -> task, reward -> synapses.

One long Brian2 `run()`; a `network_operation` at the control rate does, at each t_n = n*T_c:
read the motor spikes of [t_{n-1}, t_n), decode them into the action for [t_n, t_{n+1}), step
the task through that interval, turn its frame into events stamped inside the interval and
the events into input spikes at their steps, and set the smoothed reward the synapses read.
An event at time t in the interval reflects motion under an action decided before t_n, so
the loop is causal; the network's first response to it comes one step later.

At t_n the schedule is: the rule's T_u update (when it is due), the export of theta/w (when
due), the control step, then the synapses read the new reward. On the runtime device the
control step is a `network_operation`; on the standalone device the simulation library calls
it (`standalone.run_library`). Both exchange data through the same shared arrays.
"""

from __future__ import annotations

import logging
import math
import os
import time

import numpy as np
import pandas as pd
import brian2
from brian2 import defaultclock, ms, network_operation, second

from spore_kit.runtime import backend, standalone
from spore_kit.runtime.checkpoint import restore_runtime, runtime_state
from spore_kit.runtime.progress import advance, progress_bar
from spore_kit.runtime.signals import stop_requests
from spore_kit.errors import BackendError, NumericalError
from spore_kit.metrics import BinnedMetrics
from spore_kit.network import PlasticNetwork
from spore_kit.reward import RewardFilter

logger = logging.getLogger(__name__)

__all__ = ["ClosedLoop"]


class ClosedLoop:
    """Couples one task, sensor, encoder, decoder and plastic network for a run.

    Args:
        task, camera, encoder, decoder: built components (see their modules).
        rng: the task's generator; the sensor gets its own, spawned from it.
        network: the PlasticNetwork, built with `slots` = steps per control interval.
        dt_ms, control_dt_ms: network step and control interval.
        reward_tau_s, reward_norm_tau_s: smoothing and normalisation time constants of the
            delivered reward (`reward.RewardFilter`).
        bin_s, snapshot_every_s: metric bin and synapse snapshot intervals (multiples of T_c).
        extra_metrics: called at each bin end, returns more metrics (e.g. learning rate).
        save: called as save(metrics, snapshots, first) at every bin end and at the end, with
            the metrics table so far and the synapse snapshots not saved before, from position
            `first` of the run's snapshot sequence, so that a run that dies keeps what it had.
        recorders: see every control interval (`video.VideoRecorder`, `event_files.EventWriter`).
    """

    def __init__(self, task, camera, encoder, decoder, network: PlasticNetwork, rng, *, dt_ms, control_dt_ms,
                 reward_tau_s, bin_s, snapshot_every_s, reward_norm_tau_s=0.0, extra_metrics=None, save=None,
                 recorders=()):  # fmt: skip
        self.task, self.camera, self.encoder, self.decoder, self.network = task, camera, encoder, decoder, network
        self.dt_s, self.interval_s = dt_ms * 1e-3, control_dt_ms * 1e-3
        self.steps = int(round(control_dt_ms / dt_ms))
        self.bin_every = int(round(bin_s / self.interval_s))
        self.snapshot_every = int(round(snapshot_every_s / self.interval_s))
        self.reward = RewardFilter(reward_tau_s, self.interval_s, reward_norm_tau_s)
        self.metrics = BinnedMetrics(task.count_names, self.interval_s, network.cfg.n_motor, self.steps,
                                     network.counts.shape[1], network.footprint_bytes)  # fmt: skip
        self.extra_metrics = extra_metrics or (lambda t_s: {})
        self.save = save or (lambda metrics, snapshots, first: None)
        self.recorders = tuple(recorders)
        self.snapshots: list[pd.DataFrame] = []
        self.saved = 0  # snapshots handed to `save` so far
        self.n = 0  # control intervals done
        self.camera.reset(task.reset(rng), rng.spawn(1)[0])  # the sensor's own stream (noisy sensors)
        self.encoder.reset(rng.spawn(1)[0])  # the encoder's (spawning leaves the others' streams as they were)

    def _close_bin(self, t_s: float, live: bool = False) -> None:
        """End a metrics bin (weights exported during the run, or `live` after it), save."""
        weights = self.network.weights(live)
        if not np.all(np.isfinite(weights)):
            raise NumericalError(f"non-finite synaptic weights at t = {t_s:g} s")
        rule = self.network.rule_metrics(live, self.metrics.n_intervals)
        self.metrics.close_bin(t_s, weights, {**rule, **self.extra_metrics(t_s)})
        new = self.snapshots[self.saved :]
        self.save(self.metrics.table(), pd.concat(new, ignore_index=True) if new else None, self.saved)
        self.saved = len(self.snapshots)

    def _snapshot(self, t_s: float, live: bool = False) -> None:
        self.snapshots.append(pd.DataFrame({"t_s": t_s, **self.network.state(live)}))

    @property
    def time_s(self) -> float:
        """Simulated time of the next control step."""
        return self.n * self.interval_s

    def state(self) -> dict:
        """The loop's state between control steps (for checkpoints; the network's is Brian2's)."""
        return {
            "n": self.n, "camera": self.camera, "encoder_rng": self.encoder.rng, "decoder": self.decoder, "reward": self.reward,
            "metrics": self.metrics, "snapshots": self.snapshots, "saved": self.saved, "task": self.task.state(),
            "shared": {name: np.array(a) for name, a in self.network.shared.arrays.items()},
            "counters_at_bin": self.network.counters_at_bin.copy(),
        }  # fmt: skip

    def restore(self, state: dict) -> None:
        """Continue from `state()` of a loop built with the same configuration."""
        self.n, self.camera, self.decoder = state["n"], state["camera"], state["decoder"]
        self.encoder.rng = state["encoder_rng"]
        self.reward, self.metrics, self.snapshots = state["reward"], state["metrics"], state["snapshots"]
        self.saved = state["saved"]
        self.task.restore(state["task"])
        for name, values in state["shared"].items():
            self.network.shared.arrays[name][:] = values
        self.network.counters_at_bin = state["counters_at_bin"].copy()

    def control(self) -> None:
        """One control interval, at t_n (before the network's step n*steps)."""
        n, net, t_s = self.n, self.network, self.time_s
        spikes = net.motor_out.copy()
        if n % self.snapshot_every == 0:
            self._snapshot(t_s)
        if n > 0:
            self.metrics.add_motor_spikes(spikes)
            if n % self.bin_every == 0:
                self._close_bin(t_s)  # saves the tables, with the snapshot just taken
        action = self.decoder.decode(spikes)
        result = self.task.step(action, self.interval_s)
        events = self.camera.events(result.frame, t_s, t_s + self.interval_s)
        self.encoder.encode(events, t_s, self.dt_s, net.counts)
        self.metrics.add_input_spikes(net.counts)
        for recorder in self.recorders:
            recorder.add(t_s, self.task, result.frame, events, spikes)
        if not math.isfinite(result.reward):
            raise NumericalError(f"the task's reward is {result.reward} at t = {t_s:g} s")
        delivered = self.reward(result.reward)
        net.set_reward(delivered)
        self.metrics.add_interval(result.reward, delivered, result.counts, len(events))
        self.n += 1

    def _finish(self) -> None:
        """Account for the last interval after the run: its motor spikes, bin and snapshot."""
        t_s = self.time_s
        self.metrics.add_motor_spikes(self.network.motor_out)
        self._snapshot(t_s, live=True)  # the control step at t = duration never runs: new
        self._close_bin(t_s, live=True)

    def _run_runtime(self, net, duration_s, checkpoint, checkpoint_every_s, resume_from, requests, start_bar, show,
                     t0) -> float:  # fmt: skip
        """The runtime device: Brian2's run() in chunks of `checkpoint_every_s`, a checkpoint after
        each; a stop request ends the run after the next checkpoint (or at once without one)."""

        def control() -> None:
            if requests.signum is not None and checkpoint is None:
                net.stop()  # ends this run() after the current step
            self.control()

        net.add(network_operation(dt=self.interval_s * second, when="start", order=2, name="sk_control")(control))
        logger.info("compiling the network's Cython code (cached in %s; a model's first run takes 1-2 min, "
                    "later ones seconds)", brian2.prefs.codegen.runtime.cython.cache_dir or "~/.cython")  # fmt: skip
        net.run(0 * ms, namespace={})  # compile now, so that timing is the run's
        if resume_from is not None:
            saved = resume_from.decode(self)
            restore_runtime(net, saved["network"])
            self.restore(saved["loop"])
        build_s = time.perf_counter() - t0
        start_bar()
        while self.time_s < duration_s - 1e-9:
            chunk_start = self.time_s
            chunk = min(checkpoint_every_s or duration_s, duration_s - chunk_start)
            report = (lambda e, done, s, d, begin=chunk_start, span=chunk: show(begin + float(done) * span)) if show else None
            net.run(chunk * second, namespace={}, report=report, report_period=1 * second)
            if checkpoint is not None:
                checkpoint.save(runtime_state(net), self)
            if requests.signum is not None and self.time_s < duration_s - 1e-9:
                raise requests.stop(self.time_s, checkpoint is not None)
        return build_s

    def _run_standalone(self, net, duration_s, checkpoint, checkpoint_every_s, resume_from, requests, start_bar, show,
                        t0) -> float:  # fmt: skip
        """The standalone library, the control step its callback; checkpoints in the callback
        every `checkpoint_every_s`; a stop request ends the run at the next checkpoint (or at
        the next control step without one)."""
        net.add(standalone.controller(self.interval_s * 1e3, order=2))
        net.run(duration_s * second, namespace={})
        project = backend.standalone_dir()
        first = not os.path.exists(os.path.join(project, "main"))
        logger.info("compiling the network's C++ code in %s (%s)", project,
                    "first build of this project: 15-60 s" if first else "cached: recompiles what changed")  # fmt: skip
        backend.build_standalone(run=False)
        build_s = time.perf_counter() - t0
        start_bar()
        every = max(1, int(round(1.0 / self.interval_s)))
        saving = int(round(checkpoint_every_s / self.interval_s)) if checkpoint is not None else 0
        pending, started = resume_from, False

        def handle(step: int, state) -> None:
            nonlocal pending, started
            if not started:  # the library's main() put Brian2's SIGINT handler in place of the run's
                requests.install()
                started = True
            if pending is not None:  # the library starts at step 0: put it where the checkpoint was
                saved = pending.decode(self)
                state.restore(saved["network"])
                self.restore(saved["loop"])
                pending = None
            elif step != self.n * self.steps:  # the library and Python must stay in lockstep
                raise BackendError(f"the simulation is at step {step}, the control loop at {self.n * self.steps}")
            elif saving and self.n % saving == 0 and self.n > 0:
                checkpoint.save(state.save(), self)
                if requests.signum is not None:
                    raise requests.stop(self.time_s, True)
            if requests.signum is not None and not saving:
                raise requests.stop(self.time_s, False)
            self.control()
            if show and self.n % every == 0:
                show(self.time_s)

        standalone.run_library(brian2.device.project_dir, handle, self.network.shared.environ())
        if self.time_s < duration_s - 1e-9:
            raise KeyboardInterrupt(f"the simulation stopped at t = {self.time_s:g} s")
        return build_s

    def run(self, duration_s: float, progress: bool = True, device: str = "runtime", checkpoint=None,
            checkpoint_every_s: float | None = None, resume_from: dict | None = None) -> dict[str, float]:  # fmt: skip
        """Simulate up to `duration_s` (a multiple of the control interval) in one `run()`.

        device: "runtime" or "standalone" (then Brian2's cpp_standalone device must be active).
        checkpoint, checkpoint_every_s: `checkpoint.save` every `checkpoint_every_s`, before the
            control step then due. The runtime device runs in chunks of that length (Brian2
            continues a run exactly across `run()` calls); the standalone library saves its
            memory in the control callback (`library_state`).
        resume_from: a loaded checkpoint (`Checkpoint.load`) to continue from (restored before the runtime device's
            first chunk, or in the standalone library's first callback).

        Returns the timing (build_s, run_s, rtf); the tables were saved at every bin end (`save`).
        """
        t0 = time.perf_counter()
        defaultclock.dt = self.dt_s * second
        bar = None
        start_s = resume_from.t_s if resume_from is not None else 0.0

        def start_bar() -> None:  # when the simulation starts: its rate, ETA and rtf agree
            nonlocal bar, t_run
            logger.info("built in %.1f s; simulating %g s", time.perf_counter() - t0, duration_s - start_s)
            bar = progress_bar(duration_s, start_s, progress)
            t_run = time.perf_counter()

        def show(simulated_s: float) -> None:
            wall = time.perf_counter() - t_run
            reward = self.metrics.recent_reward
            postfix = {"rtf": f"{(simulated_s - start_s) / wall:.1f}x" if wall > 0 else "-"}
            if reward == reward:  # none yet in a new bin's first interval
                postfix["reward"] = f"{reward:.3g}"
            advance(bar, simulated_s, **postfix)

        net = self.network.network
        t_run = t0
        with stop_requests() as requests:
            if device == "runtime":
                build_s = self._run_runtime(net, duration_s, checkpoint, checkpoint_every_s, resume_from, requests,
                                            start_bar, show if progress else None, t0)  # fmt: skip
            else:
                build_s = self._run_standalone(net, duration_s, checkpoint, checkpoint_every_s, resume_from, requests,
                                               start_bar, show if progress else None, t0)  # fmt: skip
        run_s = time.perf_counter() - t_run
        if bar is not None:
            bar.close()
        self._finish()
        return {"build_s": build_s, "run_s": run_s, "rtf": (duration_s - start_s) / run_s if run_s > 0 else math.inf}
