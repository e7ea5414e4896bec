"""The report's seed-paired comparisons: with the random policy (`sweeps.against_reference`)
and with the same sweep run elsewhere (`sweeps.versus_sweep`)."""

from __future__ import annotations

import pandas as pd
import pytest

from spore_kit.errors import ResultsError
from spore_kit.results import against_reference, signed_rank_p, versus_sweep


def _sweep(levels: dict[tuple[str, int], list[float]]) -> pd.DataFrame:
    """A collected sweep's rows: one job per (policy, seed), `score` per 10 s bin."""
    rows = [{"job": job, "task": "gym", "policy": policy, "seed": seed, "t_s": 10.0 * (b + 1), "metric": "score",
             "value": v} for job, ((policy, seed), values) in enumerate(levels.items()) for b, v in enumerate(values)]  # fmt: skip
    return pd.DataFrame(rows)


def test_each_seed_is_paired_with_its_own_random_policy():
    learn = {("learn", s): [1.0 + s, 2.0 + s, 5.0 + s, 9.0 + s] for s in range(6)}  # seed s: s higher throughout
    random = {("random", s): [1.0 + s] * 4 for s in range(6)}
    table = against_reference(_sweep(learn | random), {"gym": "score"})
    (row,) = table.to_dict("records")
    assert row["condition"] == "policy=learn" and row["pairs"] == 6
    assert row["difference, all"] == pytest.approx((0 + 1 + 4 + 8) / 4)  # the seed offsets cancel in pairs
    assert row["difference, last quarter"] == pytest.approx(8.0)  # the bin ending at 40 s: (30, 40]
    assert row["p, all"] == pytest.approx(signed_rank_p([3.25] * 6)) == pytest.approx(1 / 64)


def test_a_sweep_without_the_random_policy_has_no_comparison():
    assert against_reference(_sweep({("learn", 0): [1.0], ("learn", 1): [2.0]}), {"gym": "score"}).empty


def test_any_swept_value_can_be_the_reference():
    """--paired sensor=dvs: a noisy camera's runs against the ideal camera's, seed by seed."""
    ideal = {("dvs", s): [10.0 + s] * 4 for s in range(5)}
    noisy = {("dvs_v2e", s): [8.0 + s] * 4 for s in range(5)}
    sweep = _sweep(ideal | noisy).rename(columns={"policy": "sensor"})
    (row,) = against_reference(sweep, {"gym": "score"}, key="sensor", value="dvs").to_dict("records")
    assert row["condition"] == "sensor=dvs_v2e" and row["pairs"] == 5
    assert row["difference, all"] == pytest.approx(-2.0) and row["p, all"] == pytest.approx(1.0)  # all below: p = 1
    assert against_reference(sweep, {"gym": "score"}, key="sensor", value="dvs_noisy").empty


def test_a_sweep_pairs_with_the_same_sweep_run_elsewhere():
    """--versus OTHER: each job against the job of the same condition and seed there; a key
    written 0.25 in one table and "0.25" in the other matches; a condition only one sweep ran
    is left out; the p is two-sided."""
    here = _sweep({("0.25", s): [5.0 + s, 6.0 + s] for s in range(6)}).rename(columns={"policy": "synapse.cp"})
    there = _sweep({(cp, s): [5.0 + s + (0.5 if s % 2 else -0.5), 6.0 + s] for cp in (0.0, 0.25) for s in range(6)})
    there = there.rename(columns={"policy": "synapse.cp"})
    (row,) = versus_sweep(here, there, {"gym": "score"}).to_dict("records")
    assert row["condition"] == "synapse.cp=0.25" and row["pairs"] == 6
    assert row["difference, all"] == pytest.approx(0.0) and row["p, all"] == pytest.approx(1.0)
    assert row["difference, last quarter"] == 0.0 and row["this, last quarter"] == pytest.approx(8.5)
    shifted = here.assign(value=here.value + 1.0)
    (row,) = versus_sweep(shifted, there, {"gym": "score"}).to_dict("records")
    assert row["p, last quarter"] == pytest.approx(2 * signed_rank_p([1.0] * 6)) == pytest.approx(1 / 32)
    with pytest.raises(ResultsError, match="20 s and 10 s"):
        versus_sweep(here, there[there.t_s <= 10.0], {"gym": "score"})
