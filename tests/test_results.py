"""The evidence in results/: every collected table loads, the Kaiser et al. 2019 comparison is
what `spore-kit-reproduce` writes from those tables (the site build executes the notebooks on
them: tests/test_docs.py)."""

from __future__ import annotations

import itertools
import re
import shutil
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from spore_kit import learning_speed
from spore_kit.reproduction import (ARMS, HEADLINE, KAISER2019, KEEP_SHARE, KEEPS, arms, compare, markdown, measure,
                                    overview, seed_speeds, speeds)
from spore_kit.results import full_bins, load_sweep, read_snapshots, signed_rank_p

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "results"
KAISER = RESULTS / "kaiser2019"


@pytest.mark.parametrize("sweep", sorted(p.parent.relative_to(RESULTS).as_posix() for p in RESULTS.rglob("sweep.parquet")))
def test_every_results_table_loads(sweep):
    table = load_sweep(RESULTS / sweep)
    assert {"job", "t_s", "metric", "value", "task"} <= set(table.columns) and len(table) > 0
    assert table.value.notna().all() and (table.t_s > 0).all()


# rows measured on >= 4 seeds (an ablation has no 0 h snapshot of reaching: seed n's initial
# network is the presets')
ROWS_WITH_4_SEEDS = {"presets": 17, "baseline": 15, "as_stated": 16, "small_gradient": 16}


@pytest.mark.parametrize("arm", [p.name for p in arms(KAISER)])
def test_the_comparison_is_what_the_tables_give(arm):
    table = compare(KAISER / arm, shared=KAISER)
    assert list(table.quantity) == [n.label for n in KAISER2019]
    assert (table.n >= 4).sum() >= ROWS_WITH_4_SEEDS[arm], table[["quantity", "n"]]
    written = (KAISER / "comparison.md").read_text()
    assert f"## `{arm}/`: {ARMS[arm]}\n\n{markdown(table)}" in written  # regenerate: spore-kit-reproduce results/kaiser2019
    assert learning_speed.markdown(speeds(KAISER / arm, shared=KAISER)) in written


def test_the_random_reference_is_drawn_from_the_random_sweep():
    random = load_sweep(KAISER / "random")
    assert set(random["policy"]) == {"random"} and set(random.task) == {"reaching", "lane_following"}
    assert "baseline" in [p.name for p in arms(KAISER)] and "random" not in [p.name for p in arms(KAISER)]
    table = compare(KAISER / "baseline", shared=KAISER).set_index("quantity")
    reaches = full_bins(random)  # an hour of 250 s bins ends with a 100 s one, which is left out
    assert (reaches.t_s.max(), random.t_s.max()) == (3500.0, 3600.0)
    per_job = reaches[(reaches.task == "reaching") & (reaches.metric == "reaches")].groupby("job").value.mean()
    assert table.loc["reaching, random policy: reaches per 250 s", "mean"] == pytest.approx(per_job.mean())


def test_the_signed_rank_p_is_the_share_of_sign_patterns_at_least_as_high():
    """Exact: n positive differences give 2^-n; with zeros and ties, the enumeration of all
    2^n signs of the mean ranks (a count independent of the function's recursion)."""
    assert signed_rank_p([3.0, 1.0, 2.0]) == 1 / 8 and signed_rank_p([-1.0, -2.0]) == 1.0
    assert np.isnan(signed_rank_p([0.0, 0.0]))
    rng = np.random.default_rng(12)
    for _ in range(5):
        d = np.round(rng.normal(0.3, 1.0, 9), 1)  # rounded: ties are likely
        d = np.append(d, [0.0, d[0], -d[1]])  # a zero, a tie, a tie of opposite sign
        nonzero = d[d != 0]
        ranks = pd.Series(np.abs(nonzero)).rank().to_numpy()
        w = ranks[nonzero > 0].sum()
        patterns = np.array([ranks[np.array(signs, bool)].sum() for signs in itertools.product((0, 1), repeat=len(ranks))])
        assert signed_rank_p(d) == pytest.approx(np.mean(patterns >= w - 1e-9))


def test_the_seed_paired_p_pairs_each_seed_with_its_own_reference():
    """as_stated/' annealing row against annealing off, seed n with seed n, from the tables (the
    paper's lane settings, where annealing keeps more: note 11 says why the presets' do not)."""
    table = compare(KAISER / "as_stated", shared=KAISER).set_index("quantity")
    numbers = {n.label: n for n in KAISER2019}
    on, off = (f"lane, annealing {x}: time on lane (s), last hour of 5 h" for x in ("on", "off"))
    sweep = load_sweep(KAISER / "as_stated" / "lane_following")
    seed_of = sweep.groupby("job").seed.first()
    by_seed = [measure(sweep, numbers[label]).rename(index=seed_of).sort_index() for label in (on, off)]
    assert list(by_seed[0].index) == list(by_seed[1].index) == sorted(sweep.seed.unique()) and len(by_seed[0]) >= 12
    assert table.loc[on, "pairs"] == len(by_seed[0]) and table.loc[on, "paired_p"] == signed_rank_p(by_seed[0] - by_seed[1])
    assert table.loc[on, "paired_p"] < 0.05 and table.loc[off, "pairs"] == 0 and np.isnan(table.loc[off, "paired_p"])


def test_a_missing_sweep_says_what_to_run(tmp_path):
    with pytest.raises(FileNotFoundError, match="spore-kit-collect"):
        load_sweep(tmp_path / "nothing")
    assert sorted(pd.read_parquet(KAISER / HEADLINE / "reaching" / "snapshots.parquet").t_s.unique()) == [0, 3600, 18000]


def test_an_ablation_keeps_no_0_h_snapshot():
    """Seed n's initial network is the presets' in every arm (tests/test_presets.py), so an
    ablation's snapshots start at 1 h and its 0 h row has no data of its own."""
    shots = read_snapshots(KAISER / HEADLINE / "reaching", filters=[[("t_s", "==", 0.0)]], columns=["job", "w"])
    assert len(shots) == 24 * 23040
    for arm in ("as_stated", "small_gradient", "baseline"):
        assert 0.0 not in set(pd.read_parquet(KAISER / arm / "reaching" / "snapshots.parquet", columns=["t_s"]).t_s)
        row = compare(KAISER / arm, shared=KAISER).set_index("quantity").loc["reaching, c_p = 0: weak synapses (w < 0.07) at 0 h"]
        assert row.n == 0


def test_reproduce_redraws_an_arm_from_its_tables(tmp_path):
    """`spore-kit-reproduce` on a copy holding one arm's sweep and the shared reference: each
    sweep's figures, and comparison.md with the arm's table as `compare` measures it."""
    from spore_kit.cli.reproduce import main as reproduce_main

    results = tmp_path / "kaiser2019"
    for part in ("random", "small_gradient/lane_following"):
        shutil.copytree(KAISER / part, results / part, ignore=shutil.ignore_patterns("report"))
    assert reproduce_main([str(results)]) == 0
    for figure in ("random/report/lane_following_learning.png", "small_gradient/lane_following/report/lane_following_learning.png"):
        assert (results / figure).stat().st_size > 0
    table = markdown(compare(results / "small_gradient", shared=results))
    assert f"## `small_gradient/`: {ARMS['small_gradient']}\n\n{table}" in (results / "comparison.md").read_text()
    assert "no data" not in table.split("lane, random policy: distance")[1].split("\n")[0]  # the shared reference's row


def test_the_readme_and_comparison_show_the_targets_at_a_glance():
    """comparison.md opens with the targets at a glance, `overview` of every arm's table (the
    headline first), number for number; a row per scored number, a count of each arm's met
    ones. The README and the reproduction page show the paper beside the headline arm alone,
    and the page the headline arm's learning speed."""
    tables = {arm.name: compare(arm, shared=KAISER) for arm in arms(KAISER)}
    assert list(tables)[0] == HEADLINE and set(tables) == set(ARMS)
    keeps = {arm.name: seed_speeds(arm, KEEPS, shared=KAISER) for arm in arms(KAISER)}
    glance = overview(tables, keeps)
    assert glance in (KAISER / "comparison.md").read_text()  # regenerate: spore-kit-reproduce results/kaiser2019
    headline = overview({HEADLINE: tables[HEADLINE]}, {HEADLINE: keeps[HEADLINE]})
    for page in ("README.md", "docs/reproducing.md"):
        assert headline in (ROOT / page).read_text(), f"{page}: copy the presets' targets at a glance"
    assert learning_speed.markdown(speeds(KAISER / HEADLINE, shared=KAISER)) in (ROOT / "docs/reproducing.md").read_text()
    assert headline.splitlines()[-1] == "| targets met | | | 8 of 13 |"
    rows = glance.splitlines()
    scored = [n for n in KAISER2019 if n.met is not None]
    assert len(rows) == 2 + len(scored) + len(KEEPS) + 1 and rows[-1].startswith("| targets met |")
    counts = [cell.strip() for cell in rows[-1].strip("|").split("|")][3:]
    kept = {name: [s is not None and s.share_kept() >= KEEP_SHARE for s in keeps[name]] for name in tables}
    assert counts == [f"{(t.met == True).sum() + sum(kept[name])} of {t.met.notna().sum() + sum(s is not None for s in keeps[name])}"
                      for name, t in tables.items()]  # noqa: E712


def test_the_research_notes_show_the_rule_comparison_as_reported():
    """The research notes' first rule table is results/rules/first_comparison/report/performance.md,
    which spore-kit-report writes from its sweep.parquet (every rule on both tasks, 3 seeds each);
    their calibration table is results/calibration's."""
    sweep = load_sweep(RESULTS / "rules" / "first_comparison")
    assert set(sweep.task) == {"reaching", "lane_following"} and sweep.groupby("task").job.nunique().min() == 9
    table = (RESULTS / "rules" / "first_comparison" / "report" / "performance.md").read_text()
    notes = (ROOT / "docs" / "research-notes.md").read_text()
    assert table.count("| 3 |") == 6 and table in notes
    assert (RESULTS / "calibration" / "report" / "performance.md").read_text() in notes


def test_fresh_seeds_learn_reaching_with_the_presets_alone():
    """`spore-kit task=reaching synapse.cp=0 duration=18000` on seeds no other committed run
    used (20-23): the last hour's mean >= 60 reaches per 250 s and >= 5x the same seeds'
    random policy (results/fresh_seeds, its reproduce.md)."""
    fresh = RESULTS / "fresh_seeds"
    table = compare(fresh / HEADLINE, shared=fresh).set_index("quantity")
    row = table.loc["reaching, c_p = 0: reaches per 250 s, last hour of 5 h"]
    random = table.loc["reaching, random policy: reaches per 250 s"]
    assert row.n == random.n == 4 and row.met is True and row["mean"] >= max(60.0, 5 * random["mean"])
    used = set()
    for jobs in (RESULTS.rglob("jobs.yaml")):
        if fresh not in jobs.parents:
            used |= {int(r["config"]["seed"]) for r in yaml.safe_load(jobs.read_text()).values()}
    assert not used & set(load_sweep(fresh / HEADLINE / "reaching").seed)


def test_the_numbers_the_docs_quote_are_the_tables():
    """Numbers quoted in the docs' prose, each recomputed from the committed tables."""
    fresh = compare(RESULTS / "fresh_seeds" / HEADLINE, shared=RESULTS / "fresh_seeds").set_index("quantity")
    presets = compare(KAISER / HEADLINE, shared=KAISER).set_index("quantity")
    as_stated = compare(KAISER / "as_stated", shared=KAISER).set_index("quantity")  # against random/
    reach, random = "reaching, c_p = 0: reaches per 250 s, last hour of 5 h", "reaching, random policy: reaches per 250 s"
    lane_random = "lane, random policy: time on lane (s)"

    def quoted(table, row, digits=1):
        return f"{table.loc[row, 'mean']:.{digits}f} +- {table.loc[row, 'sem']:.{digits}f}"

    reproducing = (ROOT / "docs" / "reproducing.md").read_text().replace("\n", " ")
    notes = (ROOT / "docs" / "research-notes.md").read_text().replace("\n", " ")
    assert f"{quoted(fresh, reach)} times per 250 s in the last hour against {quoted(fresh, random)}" in reproducing
    for table in (as_stated, presets):  # the paper's decoder, the preset's
        assert f"{quoted(table, random, 2)} reaches per 250 s and {quoted(table, lane_random, 2)} s on the lane" in notes
    weak = presets.loc["reaching, c_p = 0: weak synapses at 5 h", "mean"]
    assert f"**Weak synapses at 5 h (c_p = 0)**: {weak:.0f} against" in reproducing


def test_results_stay_small_enough_for_every_clone():
    assert sum(p.stat().st_size for p in RESULTS.rglob("*") if p.is_file()) < 50e6


def test_the_event_camera_page_quotes_the_robustness_tables():
    """docs/event-cameras.md's half-performance levels are what spore-kit-report --against wrote
    into results/event_cameras/*/report/against.md."""
    page = (ROOT / "docs" / "event-cameras.md").read_text().replace("\n", " ")
    for task in ("reaching", "lane"):
        written = (RESULTS / "event_cameras" / f"robust_{task}_shot" / "report" / "against.md").read_text()
        half = written.split("is reached at sensor.noise.shot_rate_hz = ")[1].split()[0]
        assert f"half at {half} Hz per pixel" in page
        mismatch = (RESULTS / "event_cameras" / f"robust_{task}_mismatch" / "report" / "against.md").read_text()
        assert "it does not fall to half up to sensor.noise.threshold_sigma = 0.4" in mismatch


def test_the_event_camera_page_quotes_the_learning_under_noise_tables():
    page = (ROOT / "docs" / "event-cameras.md").read_text().replace("\n", " ")
    report = RESULTS / "event_cameras" / "learning_v2e" / "report"
    performance = pd.read_csv(report / "performance.csv").set_index("sensor")
    for sensor in ("dvs", "dvs_v2e"):
        assert f"{performance.loc[sensor, 'mean']:.3g} +- {performance.loc[sensor, 'sem']:.2g}" in page
    paired = (report / "paired.md").read_text().splitlines()[2].split(" | ")
    assert f"costs {-float(paired[4]):.3g} reaches per 250 s over the whole run and {-float(paired[6]):.3g}" in page


NUMBER = r"-?\d+(?:\.\d+)?(?:e[+-]?\d+)?"
MEAN_SEM = re.compile(rf"(?<![\w.+-])({NUMBER}) \+- ({NUMBER})")


def _ppo_page_pairs() -> set[tuple[float, float]]:
    """The gymnasium page's PPO table, from results/kaiser2019/ppo/sweep.parquet: per arm, the
    reaches and reward per step with t > 4 h averaged per seed, then mean and s.e.m. over seeds
    (the random policy's reward over its 1 h)."""
    sweep = load_sweep(KAISER / "ppo")
    late = sweep[(sweep.t_s > 14400) & sweep.metric.isin(["reaches", "reward_mean"])]
    per_seed = late.groupby(["synapse.cp", "policy", "seed", "metric"], dropna=False).value.mean()
    stats = per_seed.groupby(level=[0, 1, 3], dropna=False).agg(["mean", "sem"])
    random = load_sweep(KAISER / "random")
    reward = random[(random.task == "reaching") & (random.metric == "reward_mean")].groupby("seed").value.mean()
    return {(m, s) for m, s in stats.itertuples(index=False)} | {(reward.mean(), reward.sem())}


def test_every_mean_and_sem_the_docs_quote_is_a_committed_table():
    """Each "mean +- s.e.m." of the README, the docs' pages and the config comments is one that a
    committed table holds (results/**/*.md or .csv, which the project's commands wrote), to the
    quoted precision, or one the gymnasium page computes from a committed sweep (its PPO table)."""
    def decimals(text: str) -> int:
        mantissa = text.split("e")[0]
        return len(mantissa.split(".")[1]) if "." in mantissa and "e" not in text else 0

    tables = {(float(a), float(b)) for p in RESULTS.rglob("*") if p.suffix in (".md", ".csv")
              for a, b in MEAN_SEM.findall(p.read_text(errors="ignore"))} | _ppo_page_pairs()  # fmt: skip
    pages = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md")), *sorted((ROOT / "conf").rglob("*.yaml"))]
    unknown = []
    for page in pages:
        for a, b in MEAN_SEM.findall(" ".join(page.read_text().split())):
            da, db = decimals(a), decimals(b)
            if not any(round(x, da) == float(a) and round(y, db) == float(b) for x, y in tables):
                unknown.append(f"{page.relative_to(ROOT)}: {a} +- {b}")
    assert not unknown, unknown
