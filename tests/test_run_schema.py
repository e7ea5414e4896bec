"""The run's keys declare what they change, and every place that must know reads it."""

from __future__ import annotations

import dataclasses

from spore_kit.run import ROLES, Run, keys_that
from spore_kit.cli.help import field_comments
from spore_kit.results.markers import HOW_NOT_WHAT


def test_every_run_key_declares_a_known_role_and_keeps_its_help():
    roles = {f.name: f.metadata.get("role", "dynamics") for f in dataclasses.fields(Run)}
    assert set(roles.values()) <= set(ROLES)
    assert set(field_comments(Run)) == set(roles)  # a declared key still has its --help comment


def test_the_roles_split_the_keys_as_checkpoints_sweeps_and_figures_need():
    # a checkpoint resumes under another duration, cache, video or checkpoint interval, not
    # another snapshot interval (its parts are on that grid) or seed
    assert set(keys_that("how", "nothing")) == {"duration", "progress", "cache_dir", "resume", "checkpoint_every",
                                                "video", "video_window", "video_starts", "video_fps"}
    assert set(HOW_NOT_WHAT) == {"resume", "progress"}  # a resumed job is the same job
    assert keys_that("record") == ("snapshot_every",)
    assert "seed" in keys_that("dynamics") and "device" in keys_that("dynamics")


def test_reading_results_needs_no_brian2():
    """The results side (tables, statistics, figures, the reproduction) imports neither Brian2
    nor a plugin's simulator: a fresh interpreter imports it and Brian2 stays unloaded."""
    import subprocess
    import sys

    code = ("import sys, spore_kit.results, spore_kit.plots, spore_kit.learning_speed, spore_kit.reproduction, "
            "spore_kit.walk; print('brian2' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr[-2000:]
    assert out.stdout.strip().splitlines()[-1] == "False"
