"""The bench's leaderboard (`spore_kit.leaderboard`, `+experiment=rules/leaderboard`): its numbers
on a sweep with known answers, and the experiment end to end at test size through the CLI."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from spore_kit.leaderboard import leaderboard, markdown
from spore_kit.tasks.reaching import Reaching


def _sweep(levels: dict[str, list[float]]) -> pd.DataFrame:
    """Reaching jobs of 2 h in 250 s bins whose reaches per bin are a constant level per rule and seed."""
    rows, job = [], 0
    for rule, per_seed in levels.items():
        for seed, level in enumerate(per_seed):
            for t in np.arange(250.0, 7250.0, 250.0):
                rows.append({"job": job, "t_s": t, "metric": "reaches", "value": level, "task": "reaching",
                             "rule": rule, "seed": seed})  # fmt: skip
            job += 1
    return pd.DataFrame(rows)


def test_levels_criterion_and_pairs_against_random():
    sweep = _sweep({"random": [8.0, 9.0, 7.0, 8.0], "good": [80.0, 70.0, 65.0, 90.0], "bad": [1.0, 2.0, 0.0, 1.0]})
    table = leaderboard(sweep, {"reaching": Reaching}).set_index("rule")
    assert table.loc["good", "level"] == pytest.approx(76.25)
    assert table.loc["good", "sem"] == pytest.approx(np.std([80, 70, 65, 90], ddof=1) / 2)
    assert table.loc["good", "median_time_s"] == 3750.0  # the first window of >= 1 h in 250 s bins: 15 bins
    assert table.loc["good", "kept"] == 1.0 and table.loc["bad", "kept"] == 0.0
    assert np.isinf(table.loc["bad", "median_time_s"])
    assert table.loc["good", "vs_random"] == pytest.approx(76.25 - 8.0)
    assert table.loc["good", "p"] == pytest.approx(1 / 16)  # all 4 seeds above: 1 of 2^4 sign patterns
    assert table.loc["bad", "p"] == pytest.approx(1.0)
    assert np.isnan(table.loc["random", "p"])
    text = markdown(table.reset_index(), {"reaching": Reaching})
    assert text.index("| good |") < text.index("| random |") < text.index("| bad |")  # best first


@pytest.mark.slow
def test_the_leaderboard_runs_and_reports_at_test_size(tmp_path):
    """Two rules on CartPole end to end (reaching's cells run in the tutorial's blocks, docs/tutorial-rule.md)."""
    cli = [sys.executable, "-c", "from spore_kit.cli.main import main; main()"]
    run = subprocess.run([*cli, "-m", "+experiment=rules/leaderboard", "task=gym", "rule=eh,random",
                          "seed=0,1", "duration=2", "metrics_bin=1", "snapshot_every=1", "progress=false",
                          "hydra.callbacks.collect.snapshots=[0,2]", f"hydra.sweep.dir={tmp_path / 'lb'}"],
                         cwd=tmp_path, capture_output=True, text=True, timeout=1500)  # fmt: skip
    assert run.returncode == 0, run.stderr[-3000:]
    report = subprocess.run([sys.executable, "-c", "from spore_kit.cli.report import main; main()", str(tmp_path / "lb")],
                            cwd=tmp_path, capture_output=True, text=True, timeout=900)  # fmt: skip
    assert report.returncode == 0, report.stderr[-3000:]
    text = (tmp_path / "lb" / "report" / "leaderboard.md").read_text()
    assert "## gym:" in text
    rows = [line for line in text.splitlines() if line.startswith(("| eh |", "| random |"))]
    assert len(rows) == 2 and all(line.split(" | ")[1] == "2" for line in rows)  # 2 rules, 2 seeds each
    updated = {line.split(" | ")[0]: line.split(" | ")[-2] for line in rows}  # weights updated per control step
    assert updated["| random"] == "0" and float(updated["| eh"]) > 0  # frozen, and learning
    assert (tmp_path / "lb" / "report" / "leaderboard.png").stat().st_size > 0


def test_an_agent_arm_without_a_network_has_no_synops_and_is_paired_with_random():
    sweep = _sweep({"random": [8.0, 9.0, 7.0, 8.0], "ppo": [20.0, 30.0, 25.0, 22.0]})
    network = sweep[(sweep.rule == "random") & (sweep.t_s == 250.0)].assign(metric="synops_per_s", value=1e4)
    table = leaderboard(pd.concat([sweep, network], ignore_index=True), {"reaching": Reaching}).set_index("rule")
    assert table.loc["random", "synops_per_s"] == 1e4 and np.isnan(table.loc["ppo", "synops_per_s"])
    assert table.loc["ppo", "vs_random"] == pytest.approx(24.25 - 8.0) and table.loc["ppo", "p"] == pytest.approx(1 / 16)


@pytest.mark.parametrize("task", ["reaching", "gym", "lane_following"])
def test_the_bench_presets_are_the_tuning_tables_choices(task):
    """Each tuned rule's preset holds the rate its tuning table chose, and that rate has the best
    final median score, log10(level / the seed's frozen level), recomputed from the table's levels
    (ties: the smaller rate)."""
    import yaml

    root = Path(__file__).resolve().parents[1]
    levels = pd.read_csv(root / "results" / "rules" / "tuning" / f"{task}.csv")
    final = levels[levels.stage == "final"]
    np.testing.assert_allclose(final.score, np.log10(final.level / final.frozen), rtol=0, atol=1e-12)
    for rule, rows in final.groupby("rule"):
        median = rows.groupby("rate").score.median()
        best = median[median == median.max()].index.min()
        assert set(rows[rows.chosen].rate) == {best}, rule
        preset = yaml.safe_load((root / "conf" / "synapse" / "bench" / task / f"{rule}.yaml").read_text())
        assert [float(v) for k, v in preset.items() if k != "defaults"] == [best], rule
