"""Sweeps for real: a joblib multirun collected by its callback, resumed, with a failing job,
the submitit local launcher, the report's figures and the notebooks executed on the results."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import matplotlib.image
import nbformat
import numpy as np
import pandas as pd
import yaml
import pytest
from nbclient import NotebookClient

from spore_kit.results import condition_label, read_snapshots
from spore_kit.cli.collect import main as collect_main
from spore_kit.cli.report import main as report_main

NOTEBOOKS = Path(__file__).resolve().parents[1] / "notebooks"
SHORT = ["duration=2", "metrics_bin=1", "snapshot_every=1", "progress=false", "device=standalone"]


def _spore_kit(*args, cwd):
    return subprocess.run(
        [sys.executable, "-c", "from spore_kit.cli.main import main; main()", *args],
        cwd=cwd, capture_output=True, text=True, timeout=1200,
    )  # fmt: skip


@pytest.fixture(scope="module")
def reaching_sweep(tmp_path_factory):
    """A 4-job reaching sweep (c_p x seed), 2 jobs at a time through the joblib launcher."""
    root = tmp_path_factory.mktemp("reaching")
    args = ["-m", "hydra/launcher=joblib", "hydra.launcher.n_jobs=2", "synapse.cp=0,1", "seed=0,1", *SHORT,
            f"hydra.sweep.dir={root / 'sweep'}"]  # fmt: skip
    out = _spore_kit(*args, cwd=root)
    assert out.returncode == 0, out.stderr[-3000:]
    return root / "sweep", args, root


@pytest.fixture(scope="module")
def lane_sweep(tmp_path_factory):
    """Annealing on and off, one seed each, through the submitit launcher's local executor."""
    root = tmp_path_factory.mktemp("lane")
    out = _spore_kit("-m", "hydra/launcher=submitit_local", "task=lane_following",
                     "synapse.anneal=true,false", *SHORT, f"hydra.sweep.dir={root / 'sweep'}", cwd=root)  # fmt: skip
    assert out.returncode == 0, out.stderr[-3000:]
    return root / "sweep"


@pytest.mark.slow
def test_joblib_sweep_is_collected_at_its_end(reaching_sweep):
    sweep, _, _ = reaching_sweep
    table = pd.read_parquet(sweep / "sweep.parquet")
    assert {"job", "t_s", "metric", "value", "seed", "synapse.cp", "task"} <= set(table.columns)
    runs = table[["job", "seed", "synapse.cp"]].drop_duplicates()
    assert len(runs) == 4
    assert set(map(tuple, runs[["seed", "synapse.cp"]].to_numpy())) == {(0, 0), (0, 1), (1, 0), (1, 1)}
    assert sorted(table.t_s.unique()) == [1.0, 2.0] and set(table.task) == {"reaching"}
    assert all((sweep / str(job) / "done.json").exists() for job in range(4))


@pytest.mark.slow
def test_rerun_sweep_skips_finished_jobs(reaching_sweep):
    sweep, args, root = reaching_sweep
    before = {job: (sweep / str(job) / "metrics.parquet").stat().st_mtime_ns for job in range(4)}
    out = _spore_kit(*args, cwd=root)
    assert out.returncode == 0, out.stderr[-3000:]
    assert out.stdout.count("already done") == 4
    assert before == {job: (sweep / str(job) / "metrics.parquet").stat().st_mtime_ns for job in range(4)}


@pytest.mark.slow
def test_failing_job_is_reported_and_the_others_collected(tmp_path):
    sweep = tmp_path / "sweep"
    out = _spore_kit("-m", "synapse.cp=0.25,-1", *SHORT, f"hydra.sweep.dir={sweep}", cwd=tmp_path)
    assert out.returncode == 1
    assert "job 1: failed: ConfigError: invalid configuration: synapse.cp=-1" in out.stderr
    assert "synapse.cp" in (sweep / "1" / "failed.txt").read_text()
    table = pd.read_parquet(sweep / "sweep.parquet")
    assert sorted(table.job.unique()) == [0] and (sweep / "0" / "done.json").exists()


@pytest.mark.slow
def test_submitit_local_launcher_runs_both_jobs(lane_sweep):
    table = pd.read_parquet(lane_sweep / "sweep.parquet")
    assert set(table["synapse.anneal"]) == {True, False} and set(table.task) == {"lane_following"}
    assert "time_on_lane_s" in set(table.metric) and table.job.nunique() == 2


def _is_figure(path: Path) -> bool:
    image = matplotlib.image.imread(path)
    return image.ndim == 3 and min(image.shape[:2]) > 100 and float(np.std(image)) > 0.01


@pytest.mark.slow
def test_report_writes_the_figures(reaching_sweep, lane_sweep):
    sweep, _, _ = reaching_sweep
    assert report_main([str(sweep)]) == 0
    assert report_main([str(lane_sweep)]) == 0
    for path in [sweep / "report" / f"reaching_{name}.png" for name in ("learning", "weights", "policy")] + [
        lane_sweep / "report" / f"lane_following_{name}.png" for name in ("learning", "weights")
    ]:
        assert path.stat().st_size > 0 and _is_figure(path), path
    assert not (lane_sweep / "report" / "lane_following_policy.png").exists()  # no pixel encoder there
    assert not (sweep / "report" / "reaching_trial.png").exists()  # four runs: no single trial
    table = pd.read_csv(sweep / "report" / "performance.csv")
    assert set(table.task) == {"reaching"} and (table.metric == "reaches").all() and (table.n >= 1).all()
    assert "| reaching |" in (sweep / "report" / "performance.md").read_text()


@pytest.mark.slow
def test_a_collected_sweep_is_whole_without_its_job_directories(reaching_sweep, lane_sweep, tmp_path):
    """sweep.parquet, snapshots.parquet and jobs.yaml are all the report needs (results/)."""
    sweep, _, _ = reaching_sweep
    assert collect_main([str(sweep), "--into", str(tmp_path / "reaching"), "--snapshots", "0,2"]) == 0
    assert collect_main([str(lane_sweep), "--into", str(tmp_path / "lane")]) == 0
    assert sorted(p.name for p in (tmp_path / "reaching").iterdir()) == ["jobs.yaml", "multirun.yaml", "snapshots.parquet",
                                                                        "sweep.parquet"]  # fmt: skip
    assert "w" not in pd.read_parquet(tmp_path / "reaching" / "snapshots.parquet").columns  # SPORE: w is Eq. 8 of theta
    snapshots = read_snapshots(tmp_path / "reaching")
    assert set(snapshots.job) == {0, 1, 2, 3} and sorted(snapshots.t_s.unique()) == [0.0, 2.0]
    assert sorted(pd.read_parquet(tmp_path / "lane" / "snapshots.parquet").t_s.unique()) == [0.0, 1.0, 2.0]
    whole = pd.read_parquet(sweep / "0" / "synapses.parquet", filters=[("t_s", "in", [0.0, 2.0])])
    np.testing.assert_allclose(snapshots[snapshots.job == 0].theta, whole.theta, rtol=1e-6)  # float32
    np.testing.assert_allclose(snapshots[snapshots.job == 0].w, whole.w, rtol=1e-6)  # derived again
    assert report_main([str(tmp_path / "reaching"), "--reference", str(tmp_path / "lane")]) == 0
    assert report_main([str(tmp_path / "lane"), "--reference", str(tmp_path / "reaching")]) == 0
    assert _is_figure(tmp_path / "reaching" / "report" / "reaching_policy.png")
    assert _is_figure(tmp_path / "lane" / "report" / "lane_following_learning.png")


@pytest.fixture(scope="module")
def one_run(reaching_sweep, tmp_path_factory):
    """A collected sweep of one run (the reaching sweep's job 0), snapshots at 0, 1 and 2 s."""
    root = tmp_path_factory.mktemp("one_run")
    shutil.copytree(reaching_sweep[0] / "0", root / "run" / "0")
    assert collect_main([str(root / "run"), "--into", str(root / "trial"), "--snapshots", "0,1,2"]) == 0
    return root / "trial"


@pytest.mark.slow
def test_a_sweep_of_one_run_is_drawn_as_the_papers_trial_figure(one_run, reaching_sweep):
    """The paper's Fig. 6: one run's curve with a red line at each collected snapshot time and
    the policy fields (b), (c), ... at those times, all on one strength scale."""
    from spore_kit import plots
    from spore_kit.results import load_sweep, load_synapses

    assert report_main([str(one_run)]) == 0
    assert _is_figure(one_run / "report" / "reaching_trial.png")
    fig = plots.trial_of(one_run, "reaches")
    curve_ax, *fields, _colorbar = fig.axes
    assert [ax.get_title() for ax in fields] == ["(b) t = 0 s", "(c) t = 1 s", "(d) t = 2 s"]
    marks = [line for line in curve_ax.get_lines() if line.get_color() == "C3"]  # the red lines
    assert sorted(line.get_xdata()[0] for line in marks) == [0.0, 1.0, 2.0]
    assert "seed=0" in curve_ax.get_title() and "synapse.cp=0" in curve_ax.get_title()
    # one scale: the largest marker of each field is in proportion to its largest push
    synapses = load_synapses(one_run, load_sweep(one_run))
    largest = [float(ax.collections[0].get_sizes().max()) for ax in fields]
    strongest = [float(plots.policy_vectors(synapses[synapses.t_s == t], 16, 16, 8).magnitude.max())
                 for t in (0.0, 1.0, 2.0)]  # fmt: skip
    np.testing.assert_allclose(np.array(largest) / max(largest), np.array(strongest) / max(strongest), rtol=1e-6)
    with pytest.raises(ValueError, match="4 runs"):
        plots.trial_of(reaching_sweep[0], "reaches")


def test_a_runs_shorter_last_bin_is_left_out_of_levels_and_curves(compose_config, tmp_path):
    """2.5 s in 1 s bins ends with a 0.5 s bin, whose counts are not comparable with a full
    bin's: levels, windows and curves of a per-bin metric take the full bins only."""
    from spore_kit.experiment import run_experiment
    from spore_kit.results import full_bins, job_means, reference_level

    run, groups = compose_config(["duration=2.5", "metrics_bin=1", "snapshot_every=1", "progress=false", "seed=0"])
    metrics = pd.read_parquet(run_experiment(run, out_dir=tmp_path, **groups)["metrics"])
    assert sorted(metrics.t_s.unique()) == [1.0, 2.0, 2.5]
    sweep = metrics.assign(job=0, task="reaching")
    assert sorted(full_bins(sweep).t_s.unique()) == [1.0, 2.0]
    rate = metrics[metrics.metric == "motor_rate_hz"].set_index("t_s").value
    mean, _, n = reference_level(sweep, "reaching", "motor_rate_hz")
    assert n == 1 and mean == pytest.approx(rate[[1.0, 2.0]].mean()) and mean != pytest.approx(rate.mean())
    assert job_means(sweep, "motor_rate_hz", window=(1.0, 2.5))[0] == pytest.approx(rate[2.0])
    # a job whose bins are all full keeps every one
    both = pd.concat([sweep, sweep[sweep.t_s <= 2.0].assign(job=1)])
    assert full_bins(both).groupby("job").t_s.max().to_dict() == {0: 2.0, 1: 2.0}


@pytest.mark.slow
def test_the_report_draws_the_reference_level(reaching_sweep):
    """--reference draws one dashed line per condition of the reference sweep at its level."""
    from matplotlib.figure import Figure

    from spore_kit import plots
    from spore_kit.results import load_sweep, reference_level

    sweep = load_sweep(reaching_sweep[0])
    mean, sem, n = reference_level(sweep[sweep["synapse.cp"] == 1], "reaching", "reaches")
    per_job = sweep[(sweep["synapse.cp"] == 1) & (sweep.metric == "reaches")].groupby("job").value.mean()
    assert n == 2 and mean == pytest.approx(per_job.mean()) and sem == pytest.approx(per_job.sem())
    ax = Figure().subplots()
    plots.reference_band(ax, mean, sem, "policy=random (n=2)")
    line, = ax.get_lines()
    assert line.get_label() == "policy=random (n=2)" and list(line.get_ydata()) == [mean, mean]
    with pytest.raises(SystemExit) as refused:
        report_main([str(reaching_sweep[0]), "--reference", str(reaching_sweep[2] / "no-such-sweep")])
    assert refused.value.code == 2


@pytest.mark.slow
@pytest.mark.parametrize("notebook", ["reaching_prior", "lane_annealing"])
def test_notebook_executes_on_a_sweep(notebook, reaching_sweep, lane_sweep, one_run, monkeypatch, tmp_path):
    sweep = reaching_sweep[0] if notebook == "reaching_prior" else lane_sweep
    monkeypatch.setenv("SPORE_KIT_SWEEP", str(sweep))
    monkeypatch.setenv("SPORE_KIT_TRIAL", str(one_run))
    nb = nbformat.read(NOTEBOOKS / f"{notebook}.ipynb", as_version=4)
    NotebookClient(nb, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(tmp_path)}}).execute()
    figures = [o for cell in nb.cells if cell.cell_type == "code" for o in cell.outputs if "image/png" in o.get("data", {})]
    assert len(figures) >= (3 if notebook == "reaching_prior" else 2)  # reaching: and the trial figure


@pytest.mark.slow
def test_sweeps_are_joined_with_their_jobs_numbered_on(reaching_sweep, lane_sweep, tmp_path):
    """Seeds run later, in another sweep, join the first: jobs 0-3 reaching, 4-5 lane following."""
    sweep, _, _ = reaching_sweep
    assert collect_main([str(sweep), str(lane_sweep), "--into", str(tmp_path / "both")]) == 0
    table = pd.read_parquet(tmp_path / "both" / "sweep.parquet")
    assert table.groupby("job").task.first().to_dict() == {0: "reaching", 1: "reaching", 2: "reaching", 3: "reaching",
                                                          4: "lane_following", 5: "lane_following"}  # fmt: skip
    lane = pd.read_parquet(lane_sweep / "sweep.parquet")
    joined = table[table.job >= 4].assign(job=lambda t: t.job - 4)[lane.columns].reset_index(drop=True)
    pd.testing.assert_frame_equal(joined, lane, check_dtype=False)
    assert sorted(pd.read_parquet(tmp_path / "both" / "snapshots.parquet").job.unique()) == list(range(6))
    assert (tmp_path / "both" / "multirun-0.yaml").exists() and (tmp_path / "both" / "multirun-1.yaml").exists()
    with pytest.raises(SystemExit):
        collect_main([str(sweep), str(lane_sweep)])


@pytest.mark.slow
def test_a_collected_folder_joins_later_sweeps_without_its_job_directories(reaching_sweep, lane_sweep, tmp_path):
    """A folder in results/ (job directories gone) takes seeds run later: its tables as they
    are, the new sweep's jobs numbered on, each sweep's multirun.yaml kept."""
    sweep, _, _ = reaching_sweep
    kept = tmp_path / "kept"
    assert collect_main([str(sweep), "--into", str(kept), "--snapshots", "0,2"]) == 0
    assert collect_main([str(kept), str(lane_sweep), "--into", str(kept), "--snapshots", "0,2"]) == 0
    table = pd.read_parquet(kept / "sweep.parquet")
    first = pd.read_parquet(sweep / "sweep.parquet")
    pd.testing.assert_frame_equal(table[table.job < 4][first.columns].reset_index(drop=True), first, check_dtype=False)
    lane = pd.read_parquet(lane_sweep / "sweep.parquet")
    joined = table[table.job >= 4].assign(job=lambda t: t.job - 4)[lane.columns].reset_index(drop=True)
    pd.testing.assert_frame_equal(joined, lane, check_dtype=False)
    shots = pd.read_parquet(kept / "snapshots.parquet")
    assert sorted(shots.job.unique()) == list(range(6)) and sorted(shots.t_s.unique()) == [0.0, 2.0]
    assert sorted(yaml.safe_load((kept / "jobs.yaml").read_text())) == list(range(6))
    assert sorted(p.name for p in kept.glob("multirun*.yaml")) == ["multirun-0.yaml", "multirun-1.yaml"]
    assert collect_main([str(kept), str(lane_sweep), "--into", str(tmp_path / "more"), "--snapshots", "5"]) == 1


def test_jobs_yaml_writes_a_part_the_jobs_share_once(tmp_path):
    """A group's config that recurs across jobs is one YAML anchor, read back equal and per job."""
    from spore_kit.results.collect import shared_parts
    from spore_kit.results.files import job_config

    network = {"n_motor": 8, "synapses_per_pair": 10, "motor": {"tau_rise_exc": 2.0, "tau_fall_exc": 20.0}}
    records = {job: {"config": {"seed": job, "network": dict(network), "policy": {"_schema_": "learn"}},
                     "choices": {"task": "reaching", "synapse": "spore_reaching", "sensor": "dvs", "encoder": "pixel_axis",
                                 "decoder": "box"}} for job in range(3)}  # fmt: skip
    text = yaml.safe_dump(shared_parts(records), sort_keys=False)
    assert yaml.safe_load(text) == records
    assert text.count("n_motor") == 1 and text.count("spore_reaching") == 1  # written once, then aliased
    assert text.count("_schema_") == 3  # a part shorter than ALIASED_CHARS is written out each time
    (tmp_path / "jobs.yaml").write_text(text)
    job_config(tmp_path, 0)["network"]["n_motor"] = 99  # each job's config is its own copy
    assert job_config(tmp_path, 1)["network"]["n_motor"] == 8


def test_a_joined_condition_is_named_by_the_keys_its_sweep_set():
    """Joined sweeps of different overrides: a key another sweep set (NaN here) is not in the label."""
    keys = ["synapse", "synapse.baseline_tau"]
    assert condition_label(keys, ("rstdp", np.nan)) == "synapse=rstdp"
    assert condition_label(keys, (np.nan, 25)) == "synapse.baseline_tau=25"
    assert condition_label(keys, (np.nan, np.nan)) == "defaults"
    assert condition_label([], ()) == "all runs"


def test_half_level_is_where_the_performance_first_falls_to_half():
    from spore_kit.results import half_level

    assert half_level([0, 1, 3, 10], [100, 80, 40, 10]) == pytest.approx(2.5)  # 80 -> 40 crosses 50 at 1 + 2 * 30/40
    assert half_level([3, 0, 1], [40, 100, 80]) == pytest.approx(2.5)  # in any order
    assert half_level([0, 1, 2], [100, 120, 60]) is None  # never down to 50
    assert half_level([0, 1], [100, 50]) == 1.0


def test_the_report_draws_performance_against_a_swept_value(reaching_sweep, tmp_path):
    import shutil

    copy = tmp_path / "sweep"
    shutil.copytree(reaching_sweep[0], copy)
    assert report_main([str(copy), "--against", "synapse.cp"]) == 0
    assert _is_figure(copy / "report" / "reaching_against.png")
    text = (copy / "report" / "against.md").read_text()
    table = pd.read_csv(copy / "report" / "performance.csv")
    for row in table.to_dict("records"):
        assert f"| reaching | {row['synapse.cp']:g} | reaches | {row['mean']:.4g} +- {row['sem']:.2g} | 2 |" in text
    assert "- reaching: " in text
    assert report_main([str(copy), "--versus", str(reaching_sweep[0])]) == 0  # the sweep against itself
    versus = (copy / "report" / "versus.md").read_text()
    for cp in table["synapse.cp"]:
        assert f"| reaching | synapse.cp={cp:g} | reaches | 2 |" in versus and versus.count("| 0 | 1 |") == 2 * len(table)
    assert report_main([str(copy), "--against", "synapse.cp", "--versus", str(reaching_sweep[0])]) == 0  # both at once
    assert (copy / "report" / "against.md").read_text() == text
    with pytest.raises(SystemExit, match="--against=seed: the sweep must vary only it"):
        report_main([str(copy), "--against", "seed"])
