"""The evidence in results/: every collected table loads, the Kaiser et al. 2019 comparison is
what `spore-kit-reproduce` writes from those tables, and the notebooks redraw the figures
from results/ with their default paths, simulating nothing."""

from __future__ import annotations

import shutil
from pathlib import Path

import nbformat
import pandas as pd
import pytest
from nbclient import NotebookClient

from spore_kit.reproduction import ARMS, KAISER2019, arms, compare, markdown, overview
from spore_kit.sweeps import full_bins, load_sweep

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "results"
KAISER = RESULTS / "kaiser2019"


@pytest.mark.parametrize("sweep", sorted(p.parent.relative_to(RESULTS).as_posix() for p in RESULTS.rglob("sweep.parquet")))
def test_every_results_table_loads(sweep):
    table = load_sweep(RESULTS / sweep)
    assert {"job", "t_s", "metric", "value", "task"} <= set(table.columns) and len(table) > 0
    assert table.value.notna().all() and (table.t_s > 0).all()


# rows measured on >= 4 seeds (the sweeps of reproduce.md)
# tiny: reaching only
ROWS_WITH_4_SEEDS = {"baseline": 16, "as_stated": 16, "small_gradient": 16, "tiny_gradient": 9}


@pytest.mark.parametrize("arm", [p.name for p in arms(KAISER)])
def test_the_comparison_is_what_the_tables_give(arm):
    table = compare(KAISER / arm, shared=KAISER)
    assert list(table.quantity) == [n.label for n in KAISER2019]
    assert (table.n >= 4).sum() >= ROWS_WITH_4_SEEDS[arm], table[["quantity", "n"]]
    written = (KAISER / "comparison.md").read_text()
    assert f"## `{arm}/`: {ARMS[arm]}\n\n{markdown(table)}" in written  # regenerate: spore-kit-reproduce results/kaiser2019


def test_the_random_reference_is_drawn_from_the_random_sweep():
    random = load_sweep(KAISER / "random")
    assert set(random["policy"]) == {"random"} and set(random.task) == {"reaching", "lane_following"}
    assert "baseline" in [p.name for p in arms(KAISER)] and "random" not in [p.name for p in arms(KAISER)]
    table = compare(KAISER / "baseline", shared=KAISER).set_index("quantity")
    reaches = full_bins(random)  # an hour of 250 s bins ends with a 100 s one, which is left out
    assert (reaches.t_s.max(), random.t_s.max()) == (3500.0, 3600.0)
    per_job = reaches[(reaches.task == "reaching") & (reaches.metric == "reaches")].groupby("job").value.mean()
    assert table.loc["reaching, random policy: reaches per 250 s", "mean"] == pytest.approx(per_job.mean())


@pytest.mark.parametrize("notebook", ["reaching_prior", "lane_annealing"])
def test_notebooks_redraw_the_results(notebook, monkeypatch):
    monkeypatch.delenv("SPORE_KIT_SWEEP", raising=False)
    monkeypatch.delenv("SPORE_KIT_REFERENCE", raising=False)
    monkeypatch.delenv("SPORE_KIT_TRIAL", raising=False)
    nb = nbformat.read(ROOT / "notebooks" / f"{notebook}.ipynb", as_version=4)
    NotebookClient(nb, timeout=600, kernel_name="python3",
                   resources={"metadata": {"path": str(ROOT / "notebooks")}}).execute()  # fmt: skip
    figures = [o for cell in nb.cells if cell.cell_type == "code" for o in cell.outputs if "image/png" in o.get("data", {})]
    assert len(figures) >= (3 if notebook == "reaching_prior" else 2)  # reaching: and the one trial
    text = "".join(o.get("text", "") for cell in nb.cells if cell.cell_type == "code" for o in cell.outputs)
    assert "runs in" in text and str(KAISER) in text


def test_a_missing_sweep_says_what_to_run(tmp_path):
    with pytest.raises(FileNotFoundError, match="spore-kit-collect"):
        load_sweep(tmp_path / "nothing")
    assert pd.read_parquet(KAISER / "baseline" / "reaching" / "snapshots.parquet").t_s.nunique() >= 3


def test_reproduce_redraws_an_arm_from_its_tables(tmp_path):
    """`spore-kit-reproduce` on a copy holding one arm's sweep and the shared reference: each
    sweep's figures, and comparison.md with the arm's table as `compare` measures it."""
    from spore_kit_cli.reproduce import main as reproduce_main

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
    """comparison.md and the README open with the targets at a glance, `overview` of every
    arm's table, number for number; a row per scored number, a count of each arm's met ones."""
    tables = {arm.name: compare(arm, shared=KAISER) for arm in arms(KAISER)}
    glance = overview(tables)
    assert glance in (KAISER / "comparison.md").read_text()  # regenerate: spore-kit-reproduce results/kaiser2019
    assert glance in (ROOT / "README.md").read_text(), "README: copy the targets at a glance of comparison.md"
    rows = glance.splitlines()
    scored = [n for n in KAISER2019 if n.met is not None]
    assert len(rows) == 2 + len(scored) + 1 and rows[-1].startswith("| targets met |")
    counts = [cell.strip() for cell in rows[-1].strip("|").split("|")][3:]
    assert counts == [f"{(t.met == True).sum()} of {t.met.notna().sum()}" for t in tables.values()]  # noqa: E712


def test_the_readme_shows_the_rule_comparison_as_reported():
    """The README's rule table is results/rules/report/performance.md, which spore-kit-report
    writes from results/rules/sweep.parquet (every rule on both tasks, 3 seeds each)."""
    sweep = load_sweep(RESULTS / "rules")
    assert set(sweep.task) == {"reaching", "lane_following"} and sweep.groupby("task").job.nunique().min() == 9
    table = (RESULTS / "rules" / "report" / "performance.md").read_text()
    assert table.count("| 3 |") == 6 and table in (ROOT / "README.md").read_text()
