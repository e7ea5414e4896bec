"""`spore-kit-collect`: a real 2-job multirun joined into sweep.parquet; missing jobs listed; a
collected snapshot replays as a policy."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pandas as pd
import pytest
import yaml

from spore_kit.compose import compose
from spore_kit.errors import ConfigError
from spore_kit.experiment import run_experiment
from spore_kit import reproduction
from spore_kit.cli import report
from spore_kit.cli.collect import main as collect_main
from spore_kit.results import TaskDeclaration, recorded_task
from spore_kit.results.collect import joined_conditions, swept
from spore_kit.tasks.reaching import Reaching


def _multirun(tmp_path, *overrides: str):
    """A real 1 s multirun of `spore-kit` into tmp_path/sweep (collected by its callback)."""
    sweep = tmp_path / "sweep"
    out = subprocess.run(
        [sys.executable, "-c", "from spore_kit.cli.main import main; main()", "-m", *overrides,
         "duration=1", "metrics_bin=0.5", "snapshot_every=0.5", "progress=false", f"hydra.sweep.dir={sweep}"],
        cwd=tmp_path, capture_output=True, text=True, timeout=900,
    )  # fmt: skip
    assert out.returncode == 0, out.stderr
    return sweep


def test_multirun_is_collected_with_swept_columns_and_missing_jobs_listed(tmp_path, capsys, monkeypatch):
    sweep = _multirun(tmp_path, "seed=0,1", "synapse.cp=0.25")
    assert collect_main([str(sweep)]) == 0
    table = pd.read_parquet(sweep / "sweep.parquet")
    assert {"job", "t_s", "metric", "value", "seed", "synapse.cp", "task"} <= set(table.columns)
    assert sorted(table.job.unique()) == [0, 1] and sorted(table.seed.unique()) == [0, 1]
    assert set(table["synapse.cp"]) == {0.25} and set(table.task) == {"reaching"}
    assert sorted(table.t_s.unique()) == [0.5, 1.0]
    # a collected job's snapshot replays (policy=file, policy.job): theta as collected, float32
    run, groups = compose(["policy=file", f"policy.path={sweep / 'snapshots.parquet'}", "policy.job=1", "policy.t_s=1",
                           "duration=0.5", "metrics_bin=0.5", "snapshot_every=0.5", "progress=false"])  # fmt: skip
    replay = pd.read_parquet(run_experiment(run, out_dir=tmp_path / "replay", **groups)["synapses"])
    own = pd.read_parquet(sweep / "1" / "synapses.parquet")
    own = own[own.t_s == 1.0].sort_values(["pre", "post", "k"]).theta.to_numpy()
    np.testing.assert_array_equal(replay[replay.t_s == 0].theta.to_numpy(), own.astype(np.float32))
    with pytest.raises(ConfigError, match=r"policy.job=None: must name one of the jobs"):
        compose(["policy=file", f"policy.path={sweep / 'snapshots.parquet'}"])
    # --snapshots none keeps the metrics and no snapshot (frozen policies: the weights are their file's)
    assert collect_main([str(sweep), "--snapshots", "none", "--into", str(tmp_path / "bare")]) == 0
    assert pd.read_parquet(tmp_path / "bare" / "sweep.parquet").equals(table)
    assert len(pd.read_parquet(tmp_path / "bare" / "snapshots.parquet")) == 0
    # each job recorded its task's declaration, and the collected sweep keeps it: the reports read
    # it without the task's plugin (the registered-task fallback is for older sweeps)
    declared = TaskDeclaration("reaches", {}, (60.0, 3600.0))
    assert TaskDeclaration.of(Reaching.declaration()) == declared
    assert recorded_task(sweep, 1) == recorded_task(tmp_path / "bare", 1) == declared
    monkeypatch.setattr(reproduction, "task_declaration", lambda task: pytest.fail("read the plugin"))
    assert report._declared(tmp_path / "bare", table, "reaching") == declared
    assert collect_main([str(tmp_path / "bare"), "--snapshots", "none", "--into", str(tmp_path / "again")]) == 0
    (sweep / "1" / "metrics.parquet").unlink()  # as if job 1 had died before its first bin
    assert collect_main([str(sweep)]) == 1
    assert "job 1: no metrics.parquet" in capsys.readouterr().err
    assert sorted(pd.read_parquet(sweep / "sweep.parquet").job.unique()) == [0]


def test_swept_values_are_typed_as_hydra_reads_them(tmp_path):
    """`synapse.lr=1e-05` is a float (YAML 1.1 reads a string), so a sweep over 1e-4, 1e-5 makes one float column."""
    job = tmp_path / "0"
    (job / ".hydra").mkdir(parents=True)
    (job / ".hydra" / "overrides.yaml").write_text(yaml.safe_dump(["synapse=rstdp", "synapse.lr=1e-05", "seed=2",
                                                                 "synapse.anneal=true", "+synapse.b=1"]))  # fmt: skip
    (job / ".hydra" / "hydra.yaml").write_text(yaml.safe_dump({"hydra": {"runtime": {"choices": {"task": "reaching"}}}}))
    assert swept(job) == {"synapse": "rstdp", "synapse.lr": 1e-05, "seed": 2, "synapse.anneal": True, "synapse.b": 1,
                           "task": "reaching"}  # fmt: skip
    assert type(swept(job)["synapse.lr"]) is float


def test_joined_sweeps_fill_the_run_keys_one_sweep_left_alone():
    """Sweep A set device and duration on its command line; sweep B (a preset) composed the same
    values: filled in, they split no condition; progress goes; the swept cp and B's policy stay."""
    from spore_kit.results import conditions

    table = pd.DataFrame({"job": [0, 1, 2], "t_s": 1.0, "metric": "reaches", "value": [1.0, 2.0, 3.0],
                          "task": "reaching", "device": ["standalone", "standalone", None],
                          "duration": [18000.0, 18000.0, None], "progress": [False, False, None],
                          "synapse.cp": [0.0, 1.0, None], "snapshot_every": [3600.0, 3600.0, None],
                          "policy": [None, None, "ppo"]})  # fmt: skip
    config = {"device": "standalone", "duration": 18000.0, "progress": True, "snapshot_every": 250.0,
              "synapse": {"cp": 1.0}}  # fmt: skip
    joined = joined_conditions(table, {0: {"config": config}, 1: {"config": config}, 2: {"config": config}})
    assert "progress" not in joined and joined["device"].tolist() == ["standalone"] * 3
    assert joined["snapshot_every"].tolist() == [3600.0, 3600.0, 250.0]  # B's composed value, which differs
    assert joined["synapse.cp"].isna().tolist() == [False, False, True]  # a group key is not filled in
    assert conditions(joined) == ["synapse.cp", "snapshot_every", "policy"]


@pytest.mark.slow
def test_a_rule_whose_w_is_its_own_keeps_w_in_the_collected_snapshots(tmp_path):
    """SPORE's collected snapshots hold theta only (w is Eq. 8 of it); R-STDP's w is not a map of
    a theta (theta is NaN), so its snapshots keep w, as the run wrote it (float32)."""
    sweep = _multirun(tmp_path, "synapse=rstdp", "seed=0")
    stored = pd.read_parquet(sweep / "snapshots.parquet")
    own = pd.read_parquet(sweep / "0" / "synapses.parquet")
    assert "w" in stored.columns and stored.theta.isna().all()
    np.testing.assert_array_equal(stored.w.to_numpy(), own.w.to_numpy().astype(np.float32))
