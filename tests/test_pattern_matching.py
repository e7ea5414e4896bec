"""The pattern-matching task (the SPORE showcase), its Poisson sensor and group readout."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from spore_kit.runtime.plain_state import decode, encode

from spore_kit.decoders.groups import Groups
from spore_kit.errors import ConfigError
from spore_kit.experiment import run_experiment
from spore_kit.sensors.poisson import Poisson
from spore_kit.tasks.pattern_matching import PatternMatching, pattern_reward

DT = 0.01  # s per control step


def _task(**fields):
    task = PatternMatching(**fields).build()
    frame = task.reset(np.random.default_rng(3))
    return task, frame


def test_phases_alternate_background_and_patterns_with_the_showcase_statistics():
    task, frame = _task()
    assert frame.shape == (1, 50) and np.all(frame == 2.0)  # background first
    assert task.patterns.min() >= 2.0 and task.patterns.max() <= 60.0
    # Gamma(0.2, 0.8)*60 clipped: P(draw < 2 Hz) = P(Gamma(0.2, 1) < 2/48) = 0.53
    assert 0.35 < np.mean(task.patterns == 2.0) < 0.7
    targets = [task.step(np.zeros(2), DT).info["target"] for _ in range(100_000)]  # 1000 s
    t = np.asarray(targets)
    starts = np.flatnonzero(np.diff(t) != 0) + 1
    lengths = np.diff(starts) * DT
    assert lengths.min() >= 0.5 - 1e-9 and lengths.max() <= 1.0 + DT + 1e-9
    # uniform on [0.5, 1]: mean 0.75 s, s.d. 0.144 s; ~1330 phases, tolerance 5 standard errors
    assert abs(lengths.mean() - 0.75) < 5 * 0.144 / math.sqrt(lengths.size)
    kinds = t[starts]
    assert np.all((kinds[1:] == -1) != (kinds[:-1] == -1))  # background and patterns alternate
    share_first = np.mean(kinds[kinds >= 0] == 0)
    assert abs(share_first - 0.5) < 5 * 0.5 / math.sqrt(np.sum(kinds >= 0))


def test_reward_is_the_showcase_sigmoid_of_the_carry_while_the_target_leads():
    assert pattern_reward(np.array([45.0, 20.0]), 0, 0.2, 25.0) == pytest.approx(0.5)
    assert pattern_reward(np.array([60.0, 20.0]), 0, 0.2, 25.0) == pytest.approx(1 / (1 + math.exp(-3.0)))
    assert pattern_reward(np.array([45.0, 20.0]), 1, 0.2, 25.0) == 0.0  # the wrong group leads
    assert pattern_reward(np.array([30.0, 30.0]), 0, 0.2, 25.0) == 0.0  # a tie: no carry
    assert pattern_reward(np.array([45.0, 20.0]), None, 0.2, 25.0) == 0.0  # background


def test_group_rates_count_over_the_window_and_restart_with_each_phase():
    task, _ = _task()
    first_switch = task.next_switch_s
    n = 0
    while task.t_s < first_switch - 1e-9:  # still in the first background phase
        result = task.step(np.array([1.0, 0.0]), DT)
        n += 1
    window = min(n, 50)  # 0.5 s of 10 ms steps
    assert result.info["rate_0_hz"] == pytest.approx(window / 0.5) and result.info["rate_1_hz"] == 0.0
    result = task.step(np.array([1.0, 0.0]), DT)  # the first pattern starts: the window restarts
    assert result.info["target"] >= 0 and result.info["rate_0_hz"] == 0.0
    assert result.counts == {"patterns": 1}


def test_the_task_continues_exactly_after_restore():
    task, _ = _task()
    rng = np.random.default_rng(0)
    for _ in range(300):
        task.step(rng.integers(0, 3, 2), DT)
    arrays = {}
    saved = decode(encode(task.state(), arrays), arrays)  # as a checkpoint holds it: plain data
    actions = rng.integers(0, 3, (500, 2))
    first = [task.step(a, DT) for a in actions]
    task.restore(saved)
    again = [task.step(a, DT) for a in actions]
    assert [r.reward for r in first] == [r.reward for r in again]
    assert all(np.array_equal(a.frame, b.frame) for a, b in zip(first, again))


def test_poisson_sensor_draws_the_frame_rates():
    sensor = Poisson().build()
    with pytest.raises(ValueError, match="random generator"):
        sensor.reset(np.zeros((1, 4)))
    sensor.reset(np.zeros((1, 4)), np.random.default_rng(1))
    rates = np.array([[0.0, 5.0, 50.0, 200.0]])
    counts, times_ok = np.zeros(4), True
    for n in range(1000):  # 10 s
        ev = sensor.events(rates, n * DT, (n + 1) * DT)
        counts += np.bincount(ev.x, minlength=4)
        times_ok &= bool(np.all((ev.t_s >= n * DT) & (ev.t_s < (n + 1) * DT)) and np.all(ev.y == 0))
    assert times_ok and counts[0] == 0
    expected = rates[0, 1:] * 10.0
    assert np.all(np.abs(counts[1:] - expected) < 5 * np.sqrt(expected))  # Poisson: s.d. sqrt(mean)
    with pytest.raises(ValueError, match="rates >= 0"):
        sensor.events(-rates, 0.0, DT)


def test_groups_decoder_counts_spikes_by_index_modulo_groups():
    decoder = Groups(n_groups=2).build(6, 1e-3, 10)
    spikes = np.zeros((10, 6))
    spikes[0, [0, 2, 3]] = 1
    spikes[5, 4] = 2
    assert decoder.decode(spikes).tolist() == [4.0, 1.0]
    assert decoder.motors_for(np.array([1.0, 0.25])).tolist() == [1.0, 0.25, 1.0, 0.25, 1.0, 0.25]
    assert [str(v) for v in Groups(n_groups=4).check_motors(3)] == [
        "network.n_motor=3: must be at least decoder.n_groups=4"]  # refused before anything is built


def test_the_composed_task_is_the_showcase(compose_config):
    run, g = compose_config(["task=pattern_matching"])
    assert (g["network"].n_motor, g["network"].synapses_per_pair, g["network"].motor.target_rate) == (20, 2, 5.0)
    assert (g["synapse"].beta, g["synapse"].cp, run.reward_tau, run.reward_norm_tau) == (5e-8, 0.25, 0.0, 750.0)
    assert type(g["sensor"]).__name__ == "Poisson" and g["encoder"].window == 1
    with pytest.raises(ConfigError, match=r"task.phase_max_s=0.1: must be >= phase_min_s"):
        compose_config(["task=pattern_matching", "task.phase_max_s=0.1"])


@pytest.mark.slow
def test_spore_learns_pattern_matching_within_minutes(compose_config, tmp_path):
    """750 s of learning, seed 0: the right group leads more often and the reward doubles.

    Measured (2 h runs, seeds 0-2, `results/pattern_matching/`): the correct fraction climbs
    from 0.49-0.53 in the first 250 s bin to 0.64-0.65 in the third, the reward from 0.025-0.028
    to 0.059-0.063. A bin holds ~165 pattern phases, so chance moves the fraction by ~0.04
    (s.d.); the thresholds keep about half of the measured gain.
    """
    overrides = ["task=pattern_matching", "duration=750", "metrics_bin=250", "snapshot_every=750", "progress=false", "seed=0",
                 "device=standalone"]  # the sweep's device: these are its job 0's first three bins
    run, g = compose_config(overrides)
    metrics = pd.read_parquet(run_experiment(run, out_dir=tmp_path, **g)["metrics"])
    wide = metrics.pivot(index="t_s", columns="metric", values="value")
    first, last = wide.iloc[0], wide.iloc[-1]
    assert last.correct_fraction - first.correct_fraction >= 0.08, wide.correct_fraction
    assert last.reward_mean >= 1.5 * first.reward_mean, wide.reward_mean


def test_the_hand_wired_map_needs_the_drawn_patterns():
    task = PatternMatching().build()
    with pytest.raises(RuntimeError, match="drawn at reset"):
        task.desired_action(np.ones((1, 50), bool))
    task.reset(np.random.default_rng(0))
    one = np.zeros((1, 50), bool)
    one[0, int(np.argmax(task.patterns[0] - task.patterns[1]))] = True
    share = task.desired_action(one)
    assert share[0] > 0 and share[1] == 0
