"""The feed-forward SPORE network and its open-loop run, built from the real Brian2 objects."""

from __future__ import annotations

import numpy as np
import pandas as pd

from spore_kit.experiment import Run, run_experiment
from spore_kit.network import FeedforwardNetwork
from spore_kit.neurons.poisson_dbl_exp import PoissonDblExp
from spore_kit.openloop import OpenLoop
from spore_kit.rules.spore import SporeRule

MOTOR = PoissonDblExp(dead_time=5.0, with_reset=False, I_e=-3.0, c_2=1.0, c_3=1.0, target_rate=5.0)


def test_open_loop_run_writes_tidy_tables(tmp_path):
    """288 -> 8 with 10 synapses per pair: 23040 synapses, k = 0..9 per pair, theta >= 0."""
    net = FeedforwardNetwork(motor=MOTOR)
    run = Run(duration=1.0, snapshot_every=0.5, seed=3)
    paths = run_experiment(run, OpenLoop(), net, SporeRule(beta=1e-7), tmp_path)
    syn = pd.read_parquet(paths["synapses"])
    assert list(syn.columns) == ["t_s", "pre", "post", "k", "theta", "w"]
    assert sorted(syn.t_s.unique()) == [0.001, 0.501]
    first = syn[syn.t_s == syn.t_s.min()]
    assert len(first) == 288 * 8 * 10
    per_pair = first.groupby(["pre", "post"]).k.apply(lambda k: tuple(sorted(k)))
    assert len(per_pair) == 288 * 8 and set(per_pair) == {tuple(range(10))}
    assert (first.theta >= 0).all() and (first.w > 0).all()  # clipped at 0, w(0) = e^-3 > 0
    # theta ~ N(0.8, 0.6) clipped at 0: the clipped mass is Phi(-0.8/0.6) = 0.0912
    assert abs(np.mean(first.theta == 0) - 0.0912) < 4 * np.sqrt(0.0912 * 0.9088 / len(first))
    metrics = pd.read_parquet(paths["metrics"])
    assert list(metrics.columns) == ["t_s", "metric", "value"]
    assert set(metrics.metric) == {"motor_rate_hz", "active_fraction"}
    assert metrics[metrics.metric == "motor_rate_hz"].value.iloc[-1] > 0


def test_same_seed_same_tables(tmp_path):
    net = FeedforwardNetwork(n_motor=2, synapses_per_pair=2, motor=MOTOR)
    tables = []
    for seed, sub in ((5, "a"), (5, "b"), (6, "c")):
        paths = run_experiment(
            Run(duration=0.5, snapshot_every=0.5, seed=seed), OpenLoop(n_input=16), net, SporeRule(), tmp_path / sub
        )
        tables.append(pd.read_parquet(paths["synapses"]))
    pd.testing.assert_frame_equal(tables[0], tables[1])
    assert not tables[0].theta.equals(tables[2].theta)
