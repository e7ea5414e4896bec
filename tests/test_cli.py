"""The `spore-kit` command: installed names, help, early refusal of bad overrides, a real run."""

from __future__ import annotations

import importlib.metadata
import shutil
import subprocess
import sysconfig
import sys
import zipfile
from pathlib import Path

import pandas as pd
import pytest
from hydra.errors import HydraException
from omegaconf.errors import OmegaConfBaseException

import spore_kit
from spore_kit.errors import ConfigError
from spore_kit.run import first_late_tick
from spore_kit.runtime.progress import advance, progress_bar
from spore_kit.cli.main import main as cli_main


def _spore_kit(*args, cwd):
    return subprocess.run(
        [sys.executable, "-c", "from spore_kit.cli.main import main; main()", *args],
        cwd=cwd, capture_output=True, text=True, timeout=600,
    )  # fmt: skip


def test_installed_under_project_names_only(tmp_path):
    probe = "import importlib.util as u; print([bool(u.find_spec(n)) for n in ('cli', 'conf', 'spore_kit.cli', 'spore_kit_conf')])"
    out = subprocess.run([sys.executable, "-c", probe], cwd=tmp_path, capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[False, False, True, True]"


def _wheel_files(tmp_path: Path, root: Path) -> set[str]:
    """The files a wheel of the tree installs: the installed distribution's record where the
    package is imported from an installed wheel (CI's `pip install .`), else (an editable
    install) a wheel built from a copy of the tree."""
    package = Path(spore_kit.__file__).resolve().parent
    if package != root / "spore_kit":
        (info,) = package.parent.glob("spore_kit-*.dist-info")
        files = importlib.metadata.Distribution.at(info).files
        return {str(f) for f in files if not str(f).startswith(("spore_kit-", "..")) and "__pycache__" not in str(f)}
    for name in ("spore_kit", "conf", "compat"):
        shutil.copytree(root / name, tmp_path / "src" / name, ignore=shutil.ignore_patterns("__pycache__", "*.c", "*.so"))
    for name in ("setup.py", "pyproject.toml", "README.md"):
        shutil.copy(root / name, tmp_path / "src" / name)
    subprocess.run([sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", "-w", str(tmp_path / "out"), str(tmp_path / "src")],
                   check=True, capture_output=True, timeout=300)  # fmt: skip
    (wheel,) = (tmp_path / "out").glob("*.whl")
    return {n for n in zipfile.ZipFile(wheel).namelist() if not n.startswith("spore_kit-")}


def test_the_wheel_holds_every_module_and_config_of_the_tree(tmp_path):
    """setup.py finds the packages: a new module, kernel (.pyx, installed compiled), code
    template (.cpp, .cython) or YAML installs with no list to edit."""
    root = Path(__file__).resolve().parents[1]
    installed = _wheel_files(tmp_path, root)
    renamed = {"spore_kit": "spore_kit", "conf": "spore_kit_conf", "compat/spore_kit_cli": "spore_kit_cli"}
    tree = {f"{renamed[top]}/{path.relative_to(root / top).as_posix()}"
            for top in renamed for path in (root / top).rglob("*") if path.suffix in (".py", ".yaml", ".cpp", ".cython") and "__pycache__" not in path.parts}  # fmt: skip
    kernels = {path.relative_to(root).with_suffix(sysconfig.get_config_var("EXT_SUFFIX")).as_posix()
               for path in (*(root / "spore_kit").rglob("*.pyx"), root / "spore_kit" / "_cython_shared")}  # fmt: skip
    assert len(kernels) > 1 and installed == tree | kernels  # and Cython's support code, which they share


def test_help_lists_the_config_groups(tmp_path):
    out = _spore_kit("--help", cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    assert "powered by Hydra" not in out.stdout and "schema/" not in out.stdout
    for group in ("synapse", "network", "task", "sensor", "encoder", "decoder", "policy"):
        assert f"\n  {group}: " in out.stdout
    assert "  task: gym | labelled_recording | lane_following | pattern_matching | reaching*" in out.stdout
    assert "sensor.model = 'log'    # log: events at log-intensity crossings" in out.stdout  # its meaning ...
    assert "the paper-era plugin's gray-level differences [gazebo_plugin | log]" in out.stdout  # ... and options
    assert "duration = 500.0    # simulated seconds" in out.stdout  # its unit, from the schema's comment
    assert "spore-kit -m synapse.cp=0,1 seed=0,1" in out.stdout


def test_help_shows_the_keys_of_the_command_it_follows(tmp_path):
    out = _spore_kit("task=lane_following", "--help", cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    assert "task.vehicle = 'bicycle'    # bicycle: exact kinematic bicycle; racecar: pybullet's racecar with physics [bicycle | racecar]" in out.stdout
    assert "encoder: pixel_axis | pooled*" in out.stdout and "synapse.anneal = True" in out.stdout




BAD = [
    ("synapse.tau_e=-1", "synapse.tau_e"),
    ("synapse.tau_g=0", "synapse.tau_g"),
    ("synapse.theta_min=6", "synapse.theta_min"),
    ("synapse.T=-0.1", "synapse.T"),
    ("synapse.beta=-1e-7", "synapse.beta"),
    ("synapse.T_u=0", "synapse.T_u"),
    ("synapse.cp=abc", "synapse.cp"),
    ("synapse.tua_e=1", "synapse.tua_e"),
    ("network.n_motor=0", "network.n_motor"),
    ("network.motor.tau_rise_exc=20", "network.motor.tau_rise_exc"),
    ("network.motor.dead_time=-1", "network.motor.dead_time"),
    ("task.wall_height_m=1", "task.wall_height_m"),
    ("task.resolution=0", "task.resolution"),
    ("sensor.model=gazebo_plgin", "sensor.model"),
    ("sensor.contrast_threshold=0", "sensor.contrast_threshold"),
    ("decoder.tau_ms=-100", "decoder.tau_ms"),
    ("control_dt=2.5", "control_dt"),
    ("metrics_bin=0.005", "metrics_bin"),
    ("task.physics_dt=0.003", "task.physics_dt"),
    ("synapse.T_u=100.5", "synapse.T_u"),
    ("task=foo", "task"),
    ("duration=0", "duration"),
    ("duration=0.0005", "duration"),
    ("dt=-1", "dt"),
    ("target=gpu", "target"),
    ("seed=1.5", "seed"),
    ("resume=true", "resume"),
    ("checkpoint_every=-5", "checkpoint_every"),
    ("checkpoint_every=0.005", "checkpoint_every"),
    ("video_fps=0", "video_fps"),
    ("reward_norm_tau=-1", "reward_norm_tau"),
    ("control_dt=50", "control_dt"),  # Brian2's standalone clocks part at t = 64.1 s (first_late_tick)
]


@pytest.mark.parametrize("override, key", BAD, ids=[b[0] for b in BAD])
def test_bad_override_is_refused_naming_the_key(override, key, compose_config):
    with pytest.raises((ConfigError, HydraException, OmegaConfBaseException)) as err:
        compose_config([override])
    assert key in str(err.value)
    if isinstance(err.value, ConfigError):
        assert [v[0] for v in err.value.violations] == [key]


def test_a_control_interval_off_the_standalone_grid_is_refused_with_when(compose_config):
    with pytest.raises(ConfigError, match=r"control_dt=50.0: falls off the 1 ms step grid of Brian2's standalone clocks at t = 64.1 s"):
        compose_config(["control_dt=50"])
    compose_config(["control_dt=50", "duration=60"])  # before it parts
    compose_config(["control_dt=50", "device=runtime"])  # Brian2's runtime compares clocks relative to dt
    # a duration of any size is scanned up to LATE_TICKS_SCANNED ticks (10 ms: 93 h on the grid)
    assert first_late_tick(50, 1, 1e308) == pytest.approx(64.1) and first_late_tick(10, 1, 1e308) is None
    with pytest.raises(ConfigError, match=r"duration=inf: must be > 0"):
        compose_config(["control_dt=20", "duration=inf"])


def test_default_config_builds(compose_config):
    run, groups = compose_config([])
    assert run.duration > 0
    assert set(groups) == {"synapse", "network", "task", "sensor", "encoder", "decoder", "policy"}
    assert groups["policy"].learns
    assert groups["synapse"].beta == 1e-7 and groups["synapse"].tau_e == 1000.0
    assert groups["network"].synapses_per_pair == 10 and groups["network"].exploration.enabled


def test_did_you_mean_for_a_misspelt_choice(compose_config):
    with pytest.raises(ConfigError, match="Did you mean 'gazebo_plugin'"):
        compose_config(["sensor.model=gazebo_plgin"])


def test_bad_override_exits_before_simulating(tmp_path):
    out = _spore_kit("synapse.tau_e=-1", "synapse.theta_max=-3", cwd=tmp_path)
    assert out.returncode != 0
    assert "synapse.tau_e=-1.0: must be > 0" in out.stderr
    assert "synapse.theta_min=-2.0: must be < theta_max=-3.0" in out.stderr
    assert not (tmp_path / "outputs").exists() or not list((tmp_path / "outputs").rglob("*.parquet"))


def test_run_writes_results_into_hydra_output_dir(tmp_path):
    out = _spore_kit(
        "duration=1", "metrics_bin=0.5", "snapshot_every=0.5", "network.synapses_per_pair=2",
        f"hydra.run.dir={tmp_path}/run", cwd=tmp_path,
    )  # fmt: skip
    assert out.returncode == 0, out.stderr
    assert f"results in {tmp_path}/run" in out.stdout
    assert "pybullet build time" not in out.stdout + out.stderr  # pybullet's import banner is silenced
    metrics = pd.read_parquet(tmp_path / "run" / "metrics.parquet")
    assert list(metrics.columns) == ["t_s", "metric", "value"]
    assert sorted(metrics.t_s.unique()) == [0.5, 1.0]
    for name in ("config.yaml", "overrides.yaml"):
        assert (tmp_path / "run" / ".hydra" / name).exists()
    assert (tmp_path / "run" / "summary.png").stat().st_size > 0


def test_the_progress_bar_redraws_rarely_in_a_file(capsys):
    """Not on a terminal (pytest's captured stderr), 1000 advances within a second draw the bar
    at most twice (its start and one redraw), not once per advance."""
    bar = progress_bar(1000.0)
    for k in range(1, 1001):
        advance(bar, float(k), rtf="1x")
    bar.close()
    assert capsys.readouterr().err.count("simulated:") <= 2


@pytest.mark.parametrize("override, line", [
    ("task=lane_folowing", "task='lane_folowing': must be one of 'gym', 'labelled_recording', 'lane_following', "
                           "'pattern_matching', 'reaching'. "
                           "Did you mean 'lane_following'?"),
    ("duration=abc", "duration='abc': must be a number"),
    ("seed=1.5", "seed='1.5': must be an integer"),
    ("synapse.foo=1", "synapse.foo='1': is not a key of synapse=spore"),
    ("task.vehicle=racecar", "task.vehicle='racecar': belongs to task=lane_following, not task=reaching"),
    ("synapse.cp=0,abc", "synapse.cp='abc': must be a number"),  # every value of a sweep is checked
])  # fmt: skip
def test_hydra_composition_errors_are_one_line_naming_key_and_value(override, line, tmp_path, monkeypatch, capsys):
    """The console entry point in this process (a new process costs ~10 s of imports)."""
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(sys, "argv", ["spore-kit", *(["-m"] if "," in override else []), override])
    with pytest.raises(SystemExit) as exited:
        cli_main()
    assert exited.value.code == 2
    err = capsys.readouterr().err
    assert [text for text in err.splitlines() if text.strip()] == ["spore-kit: invalid configuration:", f"  {line}"], err
    assert not (tmp_path / "outputs").exists() and not (tmp_path / "multirun").exists()


@pytest.mark.slow
def test_a_first_run_says_it_is_compiling_before_the_bar_starts(tmp_path):
    """An empty cache: a line names the compile step and where it is cached before the
    progress bar appears; the bar never shows a NaN reward."""
    out = subprocess.run(
        [sys.executable, "-c", "from spore_kit.cli.main import main; main()", "task=pattern_matching", "duration=2",
         "metrics_bin=1", "snapshot_every=1", "device=standalone", f"cache_dir={tmp_path / 'cache'}",
         f"hydra.run.dir={tmp_path / 'run'}"],
        cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=600,
    )  # fmt: skip
    assert out.returncode == 0, out.stdout[-3000:]
    log = out.stdout
    compiling = log.index(f"compiling the network's C++ code in {tmp_path / 'cache'}")
    assert "first build of this project" in log[compiling:compiling + 300]
    assert compiling < log.index("built in") < log.index("simulated:"), log
    assert "reward=nan" not in log


def test_the_documented_devices_are_the_behaviour(compose_config):
    """The default device is what the getting-started page says it is, and both devices it names exist."""
    from spore_kit.runtime import backend

    readme = (Path(__file__).parents[1] / "docs" / "getting-started.md").read_text()
    run, _ = compose_config([])
    assert run.device == "standalone" and "`device=standalone` (the default)" in readme
    assert set(backend.DEVICES) == {"standalone", "runtime"} and "`device=runtime` runs" in readme
    assert "Both devices checkpoint" in readme


def test_the_old_name_of_the_command_line_layer_still_imports_with_a_deprecation_warning():
    import importlib
    import sys

    import spore_kit.cli.main

    sys.modules.pop("spore_kit_cli", None)
    with pytest.warns(DeprecationWarning, match="spore_kit_cli is now spore_kit.cli"):
        old = importlib.import_module("spore_kit_cli.main")
    assert old is spore_kit.cli.main
# appended to tests/test_cli.py
def test_an_output_directory_naming_a_file_is_refused_in_one_line(tmp_path, monkeypatch, capsys):
    (tmp_path / "taken").write_text("a file")
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(sys, "argv", ["spore-kit", f"hydra.run.dir={tmp_path / 'taken'}"])
    with pytest.raises(SystemExit) as exited:
        cli_main()
    assert exited.value.code == 2
    lines = [text for text in capsys.readouterr().err.splitlines() if text.strip()]
    assert lines == ["spore-kit: invalid configuration:",
                     f"  hydra.run.dir='{tmp_path / 'taken'}': names a file, not a directory: give an output directory"]


@pytest.mark.parametrize("env_id, space", [("FrozenLake-v1", "Discrete(16)"), ("Blackjack-v1", "Tuple(")])
def test_an_observation_space_the_vector_route_cannot_code_is_named(env_id, space, compose_config):
    with pytest.raises(ConfigError) as refused:
        compose_config(["task=gym", f"task.env_id={env_id}"])
    text = str(refused.value)
    assert f"has a {space}" in text and "observation space" in text and "task.observe=render" in text, text
