"""policy=ppo, the deep-RL anchor: stable-baselines3's PPO in the network's place on the real
reaching task, a tiny sweep through the command line whose tables the report draws beside
a committed SPORE reaching sweep and the random policy's level; refusals in one line."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from spore_kit.errors import ConfigError
from spore_kit.results.collect import collect_into
from spore_kit.cli.report import report

ROOT = Path(__file__).resolve().parents[1]
CMD = [str(Path(sys.executable).parent / "spore-kit")]
# 2000 env steps, a policy update after every 500
TINY = ["task=reaching", "policy=ppo", "duration=20", "metrics_bin=10", "policy.n_steps=500", "policy.batch_size=100",
        "policy.n_epochs=2", "progress=false"]  # fmt: skip


def _metrics(job: Path) -> pd.DataFrame:
    return pd.read_parquet(job / "metrics.parquet").pivot(index="t_s", columns="metric", values="value")


@pytest.mark.slow
def test_ppo_writes_the_task_metrics_the_report_draws_beside_spore(tmp_path):
    sweep = tmp_path / "ppo"
    out = subprocess.run([*CMD, "-m", *TINY, "seed=0,1", f"hydra.sweep.dir={sweep}"], cwd=tmp_path,
                         capture_output=True, text=True)  # fmt: skip
    assert out.returncode == 0, out.stderr[-3000:]
    scratch = tmp_path / "tmp"
    scratch.mkdir()
    again = subprocess.run([*CMD, *TINY, "seed=0", f"hydra.run.dir={tmp_path / 'again'}"], cwd=tmp_path,
                           capture_output=True, text=True, env={**os.environ, "TMPDIR": str(scratch)})  # fmt: skip
    assert again.returncode == 0, again.stderr[-3000:]
    assert not list(scratch.glob("SB3-*"))  # stable-baselines3's default logger folder is not made
    first = _metrics(sweep / "0")
    # the task's rows, a bin per 10 s; the reward is the paper's raw one, which the agent gets
    assert list(first.index) == [10.0, 20.0]
    assert {"reward_mean", "reaches", "events"} <= set(first.columns) and "weak_synapses" not in first.columns
    assert (first.reward_mean == first.reward_delivered_mean).all() and (first.events > 0).all()
    pd.testing.assert_frame_equal(first, _metrics(tmp_path / "again"), check_exact=True)  # seeded: the same table
    assert not _metrics(sweep / "1").equals(first)  # another seed, another run
    # beside SPORE's committed 13 h reaching sweep (c_p = 1), with the random policy's level as a band
    joined = tmp_path / "joined"
    assert collect_into([ROOT / "results" / "kaiser2019" / "presets" / "reaching_13h", sweep], times=[0.0, 46800.0],
                        into=joined) == []  # fmt: skip
    written = {p.name: p for p in report(joined, ROOT / "results" / "kaiser2019" / "random")}
    assert {"reaching_learning.png", "reaching_weights.png", "performance.md", "learning_speed.md"} <= set(written)
    rows = written["performance.md"].read_text().splitlines()
    assert sum("| ppo |" in r for r in rows) == 1 and sum("| 1.0 |" in r for r in rows) == 1  # PPO, and SPORE's c_p = 1
    speed = [r for r in written["learning_speed.md"].read_text().splitlines() if "policy=ppo" in r]
    assert len(speed) == 1 and "| 60 reaches per 250 s over 1 h | 0 of 2 |" in speed[0]


@pytest.mark.parametrize("overrides, message", [
    (["task=gym"], "policy='ppo': trains on tasks of steering_deg or velocity_xy actions; the task takes discrete"),
    (["checkpoint_every=500"], "checkpoint_every=500.0: is not kept by policy=ppo, which trains in one piece"),
    (["policy.hidden=[]"], "policy.hidden=[]: needs one or more layer sizes >= 1"),
    (["policy.gamma=1.5"], "policy.gamma=1.5: must be in (0, 1]"),
    (["policy.batch_size=1"], "policy.batch_size=1: must be >= 2"),
])  # fmt: skip
def test_a_ppo_run_that_cannot_run_is_refused_in_one_line(overrides, message, compose_config):
    with pytest.raises(ConfigError) as err:
        compose_config(["policy=ppo", *overrides])
    assert message in str(err.value) and len(err.value.violations) == 1
