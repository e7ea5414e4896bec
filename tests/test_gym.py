"""task=gym (any gymnasium environment as a task), its encoder and decoders, spore-kit's tasks
as gymnasium environments, and NeuroBench's metrics in the tables."""

from __future__ import annotations

import math

import gymnasium
import numpy as np
import pandas as pd
import pytest
from gymnasium.utils.env_checker import check_env

from spore_kit.decoders.argmax import Argmax
from spore_kit.decoders.box import Box
from spore_kit.encoders.population import Population
from spore_kit.errors import ConfigError
from spore_kit.experiment import run_experiment
from spore_kit.metrics import BinnedMetrics
from spore_kit.sensors.observation import Sample
from spore_kit.tasks.gym import Gym


def test_population_rates_are_gaussian_fields_and_spikes_poisson():
    enc = Population(fields=5, low=[-1.0, 0.0], high=[1.0, 4.0], width=1.0, max_rate_hz=80.0).build((1, 2))
    assert enc.n_neurons == 10 and enc.neurons_of_pixel.tolist() == [[0, 1, 2, 3, 4], [5, 6, 7, 8, 9]]
    rates = enc.rates(np.array([0.25, 9.0]))  # the second value lies beyond high: clipped to 4
    centres, sigma = np.linspace(-1, 1, 5), 0.5
    assert np.allclose(rates[:5], 80 * np.exp(-0.5 * ((0.25 - centres) / sigma) ** 2))
    assert rates[9] == pytest.approx(80.0) and rates[5] == pytest.approx(80 * math.exp(-8.0))
    enc.reset(np.random.default_rng(0))
    counts = np.zeros((20_000, 10), np.int32)
    enc.encode(Sample(np.array([0.25, 9.0])), 0.0, 1e-3, counts)
    mean = rates * 1e-3
    # Poisson: the mean count per step within 5 standard errors
    assert np.all(np.abs(counts.mean(axis=0) - mean) <= 5 * np.sqrt(mean / counts.shape[0]) + 1e-12)


def test_argmax_picks_the_leading_group_and_box_reads_opponent_groups():
    argmax = Argmax(n_actions=3, tau_ms=20.0).build(6, 1e-3, 10)
    spikes = np.zeros((10, 6), np.int32)
    assert argmax.decode(spikes).tolist() == [0]  # a tie before any spike: the lowest index
    spikes[:, 2] = spikes[:, 5] = 1  # both neurons of group 2 (i mod 3)
    assert argmax.decode(spikes).tolist() == [2]
    box = Box(n_dims=2, tau_ms=50.0, scale_hz=20.0).build(8, 1e-3, 10)
    spikes = np.zeros((10, 8), np.int32)
    spikes[0, [0, 4]] = 1  # the up neurons of dimension 0 (i = 0, 4: even, (i//2) mod 2 = 0)
    a = box.decode(spikes)
    rate = math.exp(-10e-3 / 50e-3) / 50e-3  # one spike aged 10 ms, filtered (Hz)
    assert a[0] == pytest.approx(rate / 20.0) and a[1] == 0.0  # the group's mean: both its neurons fired
    spikes[:] = 0
    spikes[:, [3, 7]] = 1  # dimension 1 pushed down hard: clipped
    assert box.decode(spikes)[1] == -1.0


def test_cartpole_resets_when_it_falls_and_scores_its_episodes():
    task = Gym(env_id="CartPole-v1", terminal_reward=-1.0).build()
    frame = task.reset(np.random.default_rng(0))
    assert frame.shape == (1, 4)
    rewards, ended = [], 0
    for _ in range(200):  # always push left: an episode lasts ~10 steps
        result = task.step(np.array([0]), 0.02)
        rewards.append(result.reward)
        ended += result.counts["episodes"]
    metrics = task.bin_metrics()
    assert ended >= 5 and rewards.count(0.0) == ended  # 1 - 1 at each fall, 1 otherwise
    assert metrics["episode_return"] == pytest.approx(metrics["episode_length"] - 1)  # 1 per step, 1 - 1 at the fall
    task.close()


def test_render_route_gives_gray_frames_of_the_grid():
    task = Gym(env_id="CartPole-v1", observe="render", height=40, width=60).build()
    frame = task.reset(np.random.default_rng(0))
    assert frame.shape == (40, 60) and frame.dtype == np.float32 and 0 <= frame.min() < frame.max() <= 255
    task.close()


@pytest.mark.parametrize("overrides, message", [
    (["decoder.n_actions=4"], "decoder.n_actions=4: must equal the task's 2 actions"),
    (["decoder=box"], "decoder='box': gives box actions; the task gym takes discrete"),
    (["task.env_id=Nope-v7"], "task.env_id='Nope-v7': cannot be made by gymnasium"),
    (["encoder=pooled"], "encoder='pooled': reads events; sensor=observation gives observation"),
    (["encoder.low=[-1,0]"], "encoder.low=[-1.0, 0.0]: must hold 1 or 4 values"),
    (["checkpoint_every=100"], "checkpoint_every=100.0: needs a task that can save its state"),
    (["video=true"], "video=True: films address events"),
])  # fmt: skip
def test_a_gym_composition_that_cannot_run_is_refused_in_one_line(overrides, message, compose_config):
    with pytest.raises(ConfigError) as err:
        compose_config(["task=gym", *overrides])
    assert message in str(err.value) and len(err.value.violations) == 1


def _run(compose_config, tmp_path, overrides):
    # the bins of docs/gymnasium.md's runnable blocks: the same compiled models
    run, groups = compose_config(["task=gym", "duration=2", "metrics_bin=1", "snapshot_every=1", "progress=false",
                                  *overrides])  # fmt: skip
    run_experiment(run, out_dir=tmp_path, **groups)
    return pd.read_parquet(tmp_path / "metrics.parquet").pivot(index="t_s", columns="metric", values="value")


def test_cartpole_runs_on_the_vector_route_with_neurobenchs_metrics(compose_config, tmp_path):
    """The random policy (learning runs on the render route below)."""
    m = _run(compose_config, tmp_path, ["policy=random"])
    assert list(m.index) == [1.0, 2.0]
    assert (m.episodes > 0).all() and (m.episode_length > 5).all()  # CartPole falls within a second at random
    assert (m.events == 0).all()  # no address events on this route
    # one spike occupies one step of a neuron (dead time >= dt): sparsity = 1 - rate*dt
    assert np.allclose(m.activation_sparsity, 1 - m.motor_rate_hz * 1e-3)
    assert np.allclose(m.connection_sparsity, 1 - m.active_fraction)
    # 4 dims x 10 fields -> 20 motor neurons, one synapse per pair: B, E, W, e, g, theta, w (float64)
    assert (m.footprint_bytes == 40 * 20 * 7 * 8).all()
    # every field spikes about max_rate*exp(-d^2/2) Hz; a 100 Hz field at its centre reaches
    # its 20 synapses: synops well above zero, below 40 fields x 100 Hz x 20
    assert (m.synops_per_s > 0).all() and (m.synops_per_s < 40 * 100 * 20).all()


def test_pendulum_runs_on_the_render_route_with_a_box_action(compose_config, tmp_path):
    m = _run(compose_config, tmp_path, ["task.env_id=Pendulum-v1", "task.observe=render", "task.terminal_reward=0",
                                        "sensor=dvs", "encoder=pooled", "decoder=box",
                                        "network.n_motor=8"])  # fmt: skip
    assert (m.events > 0).all()  # the swinging pendulum moves in the frames
    assert (m.reward_mean < 0).all() and (m.reward_mean >= -16.3).all()  # Pendulum's reward range per step


def test_the_metrics_of_a_hand_computed_network():
    """Two inputs, one motor neuron, two parallel synapses per pair; w = (0.5, 0) and (0, 0)."""
    metrics = BinnedMetrics((), n_motor=1, interval_s=0.01, steps=10, n_input=2, footprint_bytes=96)
    counts = np.zeros((10, 2), np.int32)
    counts[[1, 4], 0] = 1  # input 0: 2 spikes, input 1: 3 spikes
    counts[7, 1] = 3
    metrics.add_input_spikes(counts)
    spikes = np.zeros((10, 1), np.int32)
    spikes[[2, 5, 8]] = 1
    metrics.add_motor_spikes(spikes)
    metrics.add_interval(0.0, 0.0, {}, 0)
    metrics.close_bin(0.01, np.array([0.5, 0.0, 0.0, 0.0]))
    m = metrics.table().set_index("metric").value
    assert m.synops_per_s == pytest.approx(2 * 1 / 0.01)  # input 0's 2 spikes reach 1 synapse with w > 0
    assert m.activation_sparsity == pytest.approx(1 - 3 / 10)
    assert m.connection_sparsity == 0.75 and m.footprint_bytes == 96


@pytest.mark.parametrize("env_id", ["spore_kit/Reaching-v0", "spore_kit/LaneFollowing-v0"])
def test_spore_kits_tasks_are_gymnasium_environments(env_id):
    env = gymnasium.make(env_id)
    check_env(env.unwrapped, skip_render_check=False)
    obs, _ = env.reset(seed=1)
    moved = 0
    for _ in range(50):
        obs, reward, terminated, truncated, info = env.step(env.action_space.high)
        moved += int(obs.sum())
        assert obs.shape == env.observation_space.shape and math.isfinite(reward) and not terminated
    assert moved > 0  # driving gives DVS events
    assert ("reaches" in info) if "Reaching" in env_id else ("resets" in info and "d_err_m" in info)
    env.close()


def test_the_module_prefixed_id_imports_spore_kit_first():
    env = gymnasium.make("spore_kit:spore_kit/Reaching-v0", episode_s=0.05)
    env.reset(seed=0)
    steps = 0
    while not env.step(env.action_space.sample())[3]:
        steps += 1
    assert steps == 4  # truncated at the fifth 10 ms step
    env.close()
