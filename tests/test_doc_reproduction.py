"""The reproduction page's quick command (`spore-kit-reproduce my_reproduction --run --quick`)
end to end at test size, as the page shows it (`doc_blocks`)."""

from __future__ import annotations

import pytest
from doc_blocks import ROOT, run_page

from spore_kit.reproduction import HEADLINE, compare
from spore_kit.results import load_sweep
from spore_kit.results.collect import expected_jobs


@pytest.mark.slow
def test_the_quick_reproduction_runs_end_to_end(tmp_path):
    """The reproduction page's quick command, at test size: the experiment presets run through
    Hydra's launcher into a results folder, are collected, and the comparison and the figures
    are drawn from them."""
    run_page(ROOT / "docs" / "reproducing.md", tmp_path)
    out = tmp_path / "my_reproduction"
    assert sorted(p.name for p in (out / HEADLINE).iterdir()) == ["lane_following", "random", "reaching"]  # quick: no 13 h
    random, reaching, lane = (load_sweep(out / HEADLINE / p) for p in ("random", "reaching", "lane_following"))
    assert set(random.task) == {"reaching", "lane_following"} and set(random.policy) == {"random"}
    assert sorted(reaching["synapse.cp"].unique()) == [0, 0.25, 1] and set(reaching.seed) == {0}
    assert set(lane["synapse.anneal"]) == {True, False} and reaching.t_s.max() == lane.t_s.max() == 20.0
    assert expected_jobs(out / HEADLINE / "random") == 2 and expected_jobs(out / HEADLINE / "reaching") == 3  # its preset's sweep
    for figure in ("headline.png", f"{HEADLINE}/reaching/report/reaching_learning.png",
                   f"{HEADLINE}/reaching/report/reaching_weights.png",
                   f"{HEADLINE}/lane_following/report/lane_following_learning.png",
                   f"{HEADLINE}/lane_following/report/learning_speed.md"):
        assert (out / figure).stat().st_size > 0, figure
    written = (out / "comparison.md").read_text()
    table = compare(out / HEADLINE, shared=out).set_index("quantity")
    assert table.loc["reaching, random policy: reaches per 250 s", "n"] == 1
    assert table.loc["reaching, c_p = 0: reaches per 250 s, last hour of 5 h", "n"] == 0  # 20 s runs
    assert "## The targets at a glance" in written and "Learning speed and reliability per seed" in written
