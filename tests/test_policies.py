"""Reference policies (learn, random, ideal, file) on the real closed loops: calibration checks."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from hydra.errors import HydraException

from spore_kit import plots
from spore_kit.decoders.circular import directions
from spore_kit.errors import ConfigError
from spore_kit.experiment import run_experiment
from spore_kit.policies.base import PolicyContext


def _theta(compose_config, overrides):
    """The policy's theta for the composed config, from the real task, encoder and decoder."""
    _, g = compose_config(overrides)
    task = g["task"].build()
    try:
        encoder = g["encoder"].build(task.frame_shape)
        decoder = g["decoder"].build(g["network"].n_motor, 1e-3, 10)
        return g["policy"].theta(PolicyContext(task, encoder, decoder, g["network"])), encoder
    finally:
        task.close()


def test_ideal_reaching_map_points_every_pixel_at_the_centre(compose_config):
    theta, encoder = _theta(compose_config, ["policy=ideal", "policy.theta_on=5"])
    assert theta.shape == (288 * 8, 10) and (theta == theta[:, :1]).all()
    w = np.where(theta >= 0, np.exp(theta - 3.0), 0.0)
    n = len(w)
    table = pd.DataFrame({"pre": np.repeat(np.arange(n // 8), 8), "post": np.tile(np.arange(8), n // 8), "w": w.sum(1)})
    field = plots.policy_vectors(table.assign(k=0), 16, 16, 8)
    assert (field.cos_to_goal > 0.9).all(), field.cos_to_goal.min()
    # axis neurons push along their own axis only: row y (above the centre) pushes -y
    top_row = w.sum(1).reshape(288, 8)[256]
    push_x, push_y = directions(8) @ top_row
    assert push_y < 0 and abs(push_x) < 1e-9


def test_ideal_lane_map_steers_away_from_events_near_the_lane_centre(compose_config):
    theta, encoder = _theta(compose_config, ["task=lane_following", "policy=ideal"])
    w = np.where(theta[:, 0] >= 0, np.exp(theta[:, 0] - 3.0), 0.0).reshape(64, 8)
    left, right = w[:, :4].sum(1).reshape(4, 16), w[:, 4:].sum(1).reshape(4, 16)
    # bottom block row: the right half of the image drives the left-steering population
    assert (left[3, 8:11] > 0).all() and (right[3, 8:11] == 0).all()
    assert (right[3, 5:8] > 0).all() and (left[3, 5:8] == 0).all()
    assert not ((left > 0) & (right > 0)).any()


def test_bad_policy_names_and_files_are_refused_before_anything_runs(compose_config, tmp_path):
    with pytest.raises(HydraException, match=r"policy/idael"):  # Hydra's own message
        compose_config(["policy=idael"])
    with pytest.raises(ConfigError, match=r"policy.path='.*nope.parquet': must be an existing"):
        compose_config(["policy=file", f"policy.path={tmp_path / 'nope.parquet'}"])
    (tmp_path / "text.parquet").write_text("not parquet")
    with pytest.raises(ConfigError, match=r"policy.path=.*is not a Parquet table"):
        compose_config(["policy=file", f"policy.path={tmp_path / 'text.parquet'}"])
    with pytest.raises(ConfigError, match=r"policy.keep=1.5: must be a fraction in \[0, 1\]"):
        compose_config(["policy=file", f"policy.path={tmp_path / 'text.parquet'}", "policy.keep=1.5"])


@pytest.mark.slow
def test_a_replayed_snapshot_has_the_snapshots_weights_and_stays_frozen(compose_config, tmp_path):
    run, g = compose_config(["duration=2", "metrics_bin=1", "snapshot_every=1", "progress=false", "seed=3"])
    source = pd.read_parquet(run_experiment(run, out_dir=tmp_path / "learn", **g)["synapses"])
    before, after = source[source.t_s == 0].reset_index(drop=True), source[source.t_s == 2].reset_index(drop=True)
    assert not np.array_equal(before.theta, after.theta)  # it learned (sampling noise at least)
    with pytest.raises(ConfigError, match=r"policy.t_s=1.5: is not a snapshot time"):
        compose_config(["policy=file", f"policy.path={tmp_path / 'learn' / 'synapses.parquet'}", "policy.t_s=1.5"])
    run, g = compose_config(["duration=1", "metrics_bin=1", "snapshot_every=1", "progress=false", "seed=9", "policy=file",
                             f"policy.path={tmp_path / 'learn' / 'synapses.parquet'}", "policy.t_s=2"])  # fmt: skip
    replay = pd.read_parquet(run_experiment(run, out_dir=tmp_path / "replay", **g)["synapses"])
    for t in (0.0, 1.0):
        rows = replay[replay.t_s == t].reset_index(drop=True)
        pd.testing.assert_frame_equal(rows.drop(columns="t_s"), after.drop(columns="t_s"))
    run, g = compose_config(["duration=1", "metrics_bin=1", "snapshot_every=1", "progress=false", "seed=9", "policy=file",
                             f"policy.path={tmp_path / 'learn' / 'synapses.parquet'}", "policy.t_s=2", "policy.learn=true"])  # fmt: skip
    tuned = pd.read_parquet(run_experiment(run, out_dir=tmp_path / "tuned", **g)["synapses"])
    start, end = (tuned[tuned.t_s == t].reset_index(drop=True) for t in (0.0, 1.0))
    pd.testing.assert_frame_equal(start.drop(columns="t_s"), after.drop(columns="t_s"))
    assert not np.array_equal(end.theta, after.theta)  # policy.learn=true: learning on from the snapshot
    run, g = compose_config(["duration=1", "metrics_bin=1", "snapshot_every=1", "progress=false", "seed=9", "policy=file",
                             f"policy.path={tmp_path / 'learn' / 'synapses.parquet'}", "policy.t_s=2", "policy.keep=0.1"])  # fmt: skip
    lesioned = pd.read_parquet(run_experiment(run, out_dir=tmp_path / "lesion", **g)["synapses"])
    rows = lesioned[lesioned.t_s == 1.0].reset_index(drop=True)
    kept = np.argsort(-after.theta.to_numpy(), kind="stable")[: round(0.1 * len(after))]
    np.testing.assert_array_equal(rows.theta[kept], after.theta[kept])  # the strongest tenth, untouched
    others = np.setdiff1d(np.arange(len(after)), kept)
    np.testing.assert_array_equal(rows.theta[others], np.minimum(after.theta[others], -1.0))
    assert (rows.w[others] == 0).all() and (rows.w[kept] > 0).all()


def _per_bin(compose_config, tmp_path, overrides, metric):
    run, g = compose_config(["progress=false", *overrides])
    metrics = pd.read_parquet(run_experiment(run, out_dir=tmp_path, **g)["metrics"])
    return metrics[metrics.metric == metric].set_index("t_s").value


@pytest.mark.slow
def test_reaching_ideal_beats_random_and_never_stalls(compose_config, tmp_path):
    """60 s, learning off. The ideal map (theta 5, the strongest weights SPORE allows) drives the
    motor neurons hard: with the examples' adaptive threshold they fell silent for good after
    ~30 s; now every 2 s bin has DVS events and motor spikes. Calibration measured ~330 ideal
    and ~5 random reaches per 250 s (docs/research-notes.md, note 1): ~80 and ~1 in 60 s; the bounds
    leave 2-3x margins."""
    common = ["duration=60", "metrics_bin=2", "snapshot_every=60", "seed=0", "device=standalone"]
    ideal = _per_bin(compose_config, tmp_path / "ideal", [*common, "policy=ideal", "policy.theta_on=5"], "reaches")
    random = _per_bin(compose_config, tmp_path / "random", [*common, "policy=random"], "reaches")
    assert ideal.sum() > 30 and ideal.sum() > 5 * (random.sum() + 1), (ideal.sum(), random.sum())
    metrics = pd.read_parquet(tmp_path / "ideal" / "metrics.parquet").pivot(index="t_s", columns="metric", values="value")
    assert (metrics.events > 0).all() and (metrics.motor_rate_hz > 0).all()


@pytest.mark.slow
def test_lane_hand_wired_policy_stays_on_the_lane_random_does_not(compose_config, tmp_path):
    """100 s, learning off: the hand-wired map never leaves the right lane (calibration: 0 resets
    in 4 x 1000 s); the frozen random weights leave it every ~10 s (calibration, seed 0: one
    every 5.5 s, so ~18 expected here; fewer than 4 has Poisson probability 1e-5)."""
    common = ["task=lane_following", "duration=100", "metrics_bin=100", "snapshot_every=100", "seed=0",
              "device=standalone"]
    ideal = _per_bin(compose_config, tmp_path / "ideal", [*common, "policy=ideal"], "resets")
    random = _per_bin(compose_config, tmp_path / "random", [*common, "policy=random"], "resets")
    assert ideal.sum() == 0 and random.sum() >= 4, (ideal.sum(), random.sum())


def test_a_motionless_ball_moves_again_within_seconds(compose_config, tmp_path):
    """No visual drive at all (every weight 0): the exploration neuron and the motor neurons'
    spontaneous rate move the ball within 2 s, again and again."""
    overrides = ["duration=10", "metrics_bin=2", "snapshot_every=10", "policy=ideal", "policy.theta_on=-2"]
    run, g = compose_config(["progress=false", *overrides])
    metrics = pd.read_parquet(run_experiment(run, out_dir=tmp_path, **g)["metrics"])
    wide = metrics.pivot(index="t_s", columns="metric", values="value")
    assert (wide.weak_synapses == 23040).all()
    assert (wide.events > 0).all() and (wide.motor_rate_hz > 0).all(), wide[["events", "motor_rate_hz"]]
