"""The task presets carry the reproduction's settings, the paper's experiments are presets, and
the headline arm of results/kaiser2019 is exactly what those presets run."""

from __future__ import annotations

import copy
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml
from hydra import compose, initialize_config_module
from omegaconf import OmegaConf, open_dict

from spore_kit.compose import store_schemas
from spore_kit.reproduction import HEADLINE

ROOT = Path(__file__).resolve().parents[1]
KAISER = ROOT / "results" / "kaiser2019"
RULES = "spore,spore_baseline,rstdp,mstdp,mstdpet,rmax,eh,static,random"  # the leaderboard's arms
HOW_IT_RAN = {"progress", "snapshot_every", "device"}  # keys that do not change what a run computes
# keys added after the committed jobs ran, whose defaults compute what ran then (sensor.noise:
# off, the ideal DVS, bit for bit: test_event_kernels, test_dvs_noise; sensor.record: off;
# network.count_weight_changes: off, which adds no code to the network; task.start: fixed, the
# one start every committed lane job used; task.reset_hold_s: 0, the reset at once they all had;
# synapse.T_lambda: 0, a constant T, the same tables bit for bit)
ADDED_SINCE = {"sensor": {"noise", "record"}, "network": {"count_weight_changes"}, "task": {"start", "reset_hold_s"},
               "synapse": {"T_lambda"}}
# the paper's lane-following settings as stated, one override away (conf/task/lane_following.yaml)
AS_STATED_LANE = ["decoder.mode=difference", "synapse.baseline_tau=0", "synapse.max_param_change=40"]


def _composed(overrides: list[str]) -> tuple[dict, dict]:
    """(the composed config as plain data, hydra's part) for `overrides`, as `spore-kit` composes it."""
    store_schemas()
    with initialize_config_module("spore_kit_conf", version_base="1.3"):
        cfg = compose("config", overrides=overrides, return_hydra_config=True)
    hydra = OmegaConf.to_container(cfg.hydra, resolve=False)
    with open_dict(cfg):
        del cfg["hydra"]
    return OmegaConf.to_container(cfg, resolve=True), hydra


def test_the_task_presets_compose_to_the_documented_values(compose_config):
    _, reaching = compose_config(["task=reaching"])
    _, lane = compose_config(["task=lane_following"])
    for groups in (reaching, lane):  # the paper's shared SPORE parameters (its Table)
        rule = groups["synapse"]
        assert (rule.T, rule.beta, rule.tau_g, rule.theta_min, rule.theta_max) == (0.1, 1e-7, 50000.0, -2.0, 5.0)
    assert (reaching["synapse"].c_g, reaching["synapse"].tau_e, reaching["synapse"].anneal) == (1e-6, 1000.0, False)
    assert (lane["synapse"].c_g, lane["synapse"].tau_e, lane["synapse"].anneal, lane["synapse"].cp) == (1.0, 2000.0, True, 0.25)
    assert (lane["synapse"].baseline_tau, lane["synapse"].max_param_change, lane["decoder"].mode) == (25.0, 10.0, "ratio")
    # the module's literal default is one override away
    assert compose_config(["task=reaching", "synapse.c_g=1"])[1]["synapse"].c_g == 1.0


@pytest.mark.parametrize("preset, jobs, sweep", [
    ("kaiser2019/reaching_priors", 24, {"synapse.cp": "0,0.25,1", "seed": "range(8)"}),
    ("kaiser2019/reaching_prior_13h", 4, {"seed": "range(4)"}),
    ("kaiser2019/lane_annealing", 24, {"synapse.anneal": "true,false", "seed": "range(12)"}),
    ("kaiser2019/random_policy", 24, {"task": "reaching,lane_following", "seed": "range(12)"}),
    ("rules/leaderboard", 216, {"task": "reaching,lane_following,gym", "rule": RULES, "seed": "range(8)"}),
    ("rules/leaderboard_quick", 27, {"task": "reaching,lane_following,gym", "rule": RULES, "seed": "0"}),
])
def test_each_experiment_preset_carries_its_sweep(preset, jobs, sweep):
    from hydra._internal.core_plugins.basic_sweeper import BasicSweeper
    from hydra.core.override_parser.overrides_parser import OverridesParser

    _, hydra = _composed([f"+experiment={preset}"])
    params = hydra["sweeper"]["params"]
    assert params == sweep
    parsed = OverridesParser.create().parse_overrides([f"{k}={v}" for k, v in params.items()])
    assert sum(len(batch) for batch in BasicSweeper.split_arguments(parsed, None)) == jobs
    assert hydra["callbacks"]["collect"]["snapshots"][0] == 0  # the initial weights, for the weak counts at 0 h


@pytest.mark.parametrize("arm, sweep, overrides", [
    (HEADLINE, "reaching", ["+experiment=kaiser2019/reaching_priors"]),
    (HEADLINE, "reaching_13h", ["+experiment=kaiser2019/reaching_prior_13h"]),
    (HEADLINE, "lane_following", ["+experiment=kaiser2019/lane_annealing"]),
    ("as_stated", "lane_following", ["+experiment=kaiser2019/lane_annealing", *AS_STATED_LANE]),
])  # fmt: skip
def test_the_headline_and_as_stated_arms_are_what_their_presets_run(arm, sweep, overrides):
    """Every job of <arm>/<sweep> ran the config that the experiment preset composes today
    (as_stated: with the paper's lane settings) with the job's swept values (the jobs that ran
    before the reaching preset's c_g = 1e-6 set it on the command line, to the same value), but
    for keys that only say how it ran."""
    records = yaml.safe_load((KAISER / arm / sweep / "jobs.yaml").read_text())
    base, hydra = _composed(overrides)
    assert len(records) >= 4
    for record in records.values():
        _same_but_swept(record["config"], base, list(hydra["sweeper"]["params"]))


@pytest.mark.parametrize("folder, lane", [(f"{HEADLINE}/random", []), ("random", AS_STATED_LANE)])
def test_the_random_references_are_what_their_preset_runs(folder, lane):
    """presets/random is the headline's reference, random/ the ablations' (the paper's lane settings)."""
    records = yaml.safe_load((KAISER / folder / "jobs.yaml").read_text())
    bases = {"reaching": _composed(["+experiment=kaiser2019/random_policy", "task=reaching"])[0],
             "lane_following": _composed(["+experiment=kaiser2019/random_policy", "task=lane_following", *lane])[0]}
    assert len(records) == 24
    for record in records.values():
        _same_but_swept(record["config"], bases[record["choices"]["task"]], ["seed"])


@pytest.mark.parametrize("sweep, overrides, swept", [
    ("robust_reaching_mismatch", ["+experiment=event_cameras/robust_reaching"], ["sensor.noise.threshold_sigma", "seed"]),
    ("robust_reaching_shot", ["+experiment=event_cameras/robust_reaching", "sensor.noise.threshold_sigma=0"],
     ["sensor.noise.shot_rate_hz", "seed"]),
    ("robust_lane_mismatch", ["+experiment=event_cameras/robust_lane"], ["sensor.noise.threshold_sigma", "seed"]),
    ("robust_lane_shot", ["+experiment=event_cameras/robust_lane", "sensor.noise.threshold_sigma=0"],
     ["sensor.noise.shot_rate_hz", "seed"]),
    ("learning_v2e", ["+experiment=event_cameras/learning_v2e"], ["sensor", "seed"]),
])  # fmt: skip
def test_the_event_camera_results_are_what_their_presets_run(sweep, overrides, swept):
    """results/event_cameras/<sweep>: every job ran its preset with the command line of
    results/event_cameras/README.md and the job's swept values."""
    records = yaml.safe_load((ROOT / "results" / "event_cameras" / sweep / "jobs.yaml").read_text())
    base, _ = _composed(overrides)
    assert len(records) >= 8
    for record in records.values():
        _same_but_swept(record["config"], base, swept)


def _same_but_swept(ran: dict, base: dict, swept: list[str]) -> None:
    """`ran` equals `base` with `ran`'s values of the `swept` keys (dotted) put in, but for the
    keys that only say how a run ran."""
    expected = copy.deepcopy(base)
    for dotted in swept:
        *parents, key = dotted.split(".")
        node, source = expected, ran
        for part in parents:
            node, source = node[part], source[part]
        node[key] = source[key]
    for group, keys in ADDED_SINCE.items():
        for key in keys - set(ran.get(group) or {}):
            expected.get(group, {}).pop(key, None)
    differ = {k for k in expected if expected[k] != ran.get(k)} - HOW_IT_RAN
    assert not differ, {k: (expected[k], ran.get(k)) for k in differ}


@pytest.mark.slow
def test_an_ablation_starts_from_the_presets_initial_network(compose_config, tmp_path):
    """Seed n's initial theta is drawn by the network from the seed alone, whatever the rule's
    parameters: the presets and an ablation (another c_g, a reward baseline) start alike, so
    an ablation's folder needs no 0 h snapshot of its own."""
    from spore_kit.experiment import run_experiment

    short = ["task=lane_following", "seed=3", "duration=0.5", "metrics_bin=0.5", "snapshot_every=0.5", "progress=false"]
    first = []
    for variant in ([], ["synapse.c_g=0.0001", "synapse.baseline_tau=25"]):
        run, groups = compose_config(short + variant)
        paths = run_experiment(run, out_dir=tmp_path / str(len(first)), **groups)
        shots = pd.read_parquet(paths["synapses"])
        first.append(shots[shots.t_s == 0].sort_values(["pre", "post", "k"]).theta.to_numpy())
    np.testing.assert_array_equal(first[0], first[1])
