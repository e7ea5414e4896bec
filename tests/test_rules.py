"""Every registered plasticity rule meets the rule contract (spore_kit/rules/base.py): it
composes with every task, runs in closed loop on the real simulator, and a frozen copy of it
keeps its weights."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from spore_kit.experiment import run_experiment
from spore_kit.registry import import_all, registered
from spore_kit.rules.base import Rule
from spore_kit.schema import Schema
from recordings import inputs

import_all()
RULES = sorted(registered()["synapse"])
TASKS = sorted(registered()["task"])
SHORT = ["duration=2", "metrics_bin=1", "snapshot_every=1", "progress=false", "seed=3"]


@pytest.mark.parametrize("rule", RULES)
@pytest.mark.parametrize("task", TASKS)
def test_every_rule_composes_with_every_task(compose_config, rule, task):
    _, groups = compose_config([f"task={task}", *inputs(task), f"synapse={rule}"])
    synapse = groups["synapse"]
    assert isinstance(synapse, Rule) and isinstance(synapse, Schema)
    assert type(synapse) is registered()["synapse"][rule]
    assert not list(synapse.check())
    assert synapse.frozen().learning_rate(100.0) == 0.0
    assert synapse.update_period_ms is None or synapse.update_period_ms > 0  # None: every step
    assert "w" in synapse.exports and set(synapse.exports) <= {"theta", "w"}


@pytest.mark.slow
@pytest.mark.parametrize("rule", RULES)
def test_every_rule_runs_in_closed_loop_and_frozen_keeps_its_weights(tmp_path, compose_config, rule):
    tables = {}
    for policy in ("learn", "random"):
        run, groups = compose_config([f"synapse={rule}", f"policy={policy}", *SHORT])
        paths = run_experiment(run, out_dir=tmp_path / policy, **groups)
        tables[policy] = pd.read_parquet(paths["metrics"]), pd.read_parquet(paths["synapses"])
    metrics, synapses = tables["learn"]
    assert list(synapses.columns) == ["t_s", "pre", "post", "k", "theta", "w"]
    assert sorted(synapses.t_s.unique()) == [0.0, 1.0, 2.0]
    assert np.isfinite(synapses.w).all() and (synapses.w >= 0).all()
    has_theta = "theta" in groups["synapse"].exports
    assert np.isfinite(synapses.theta).all() if has_theta else synapses.theta.isna().all()
    rate = metrics[metrics.metric == "learning_rate"].value.to_numpy()
    np.testing.assert_allclose(rate, [groups["synapse"].learning_rate(t) for t in (1.0, 2.0)])
    frozen = tables["random"][1].pivot_table(index=["pre", "post", "k"], columns="t_s", values="w")
    assert np.ptp(frozen.to_numpy(), axis=1).max() == 0.0  # policy=random: the rule's frozen copy
    start = synapses[synapses.t_s == 0.0]
    pd.testing.assert_frame_equal(start.reset_index(drop=True), tables["random"][1].query("t_s == 0").reset_index(drop=True))


def test_static_weights_are_spores_map_of_theta_and_never_change(tmp_path, compose_config):
    run, groups = compose_config(["synapse=static", *SHORT])
    synapses = pd.read_parquet(run_experiment(run, out_dir=tmp_path, **groups)["synapses"])
    np.testing.assert_allclose(synapses.w, np.where(synapses.theta >= 0, np.exp(synapses.theta - 3.0), 0.0), rtol=1e-12)
    per_synapse = synapses.pivot_table(index=["pre", "post", "k"], columns="t_s", values="w")
    assert np.ptp(per_synapse.to_numpy(), axis=1).max() == 0.0
