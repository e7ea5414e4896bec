"""A rule defined outside the package, in a module written here at test time, runs from the CLI:
one module (listed in SPORE_KIT_PLUGINS) plus one YAML (in a config dir on hydra.searchpath)."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap

import numpy as np
import pandas as pd
import pytest

CMD = [sys.executable, "-c", "from spore_kit_cli.main import main; main()"]

RULE = '''
"""A user's rule: fixed synapses at a fraction of SPORE's weights."""
import dataclasses

from spore_kit.registry import register
from spore_kit.rules.static import StaticRule


@register("synapse", "scaled_static")
@dataclasses.dataclass(frozen=True)
class ScaledStatic(StaticRule):
    w0: float = 0.25  # a quarter of SPORE's weight scale
'''

PRESET = """
defaults:
  - /schema/synapse/scaled_static@_here_
  - _self_
w0: 0.5
"""


def _user_files(root):
    (root / "user_pkg").mkdir()
    (root / "user_pkg" / "my_rules.py").write_text(textwrap.dedent(RULE))
    (root / "myconf" / "synapse").mkdir(parents=True)
    (root / "myconf" / "synapse" / "half_weights.yaml").write_text(PRESET)


def _run(root, *args, plugins="my_rules"):
    env = {**os.environ, "PYTHONPATH": str(root / "user_pkg"), "SPORE_KIT_PLUGINS": plugins}
    return subprocess.run([*CMD, *args], cwd=root, env=env, capture_output=True, text=True, timeout=900)


@pytest.mark.slow
def test_a_rule_from_the_users_module_runs_from_the_cli(tmp_path):
    _user_files(tmp_path)
    out = _run(tmp_path, f"hydra.searchpath=[file://{tmp_path / 'myconf'}]", "synapse=half_weights", "duration=2",
               "metrics_bin=1", "snapshot_every=1", "progress=false", f"hydra.run.dir={tmp_path / 'run'}")  # fmt: skip
    assert out.returncode == 0, out.stderr[-3000:]
    synapses = pd.read_parquet(tmp_path / "run" / "synapses.parquet")
    expected = np.where(synapses.theta >= 0, 0.5 * np.exp(synapses.theta - 3.0), 0.0)  # the preset's w0
    np.testing.assert_allclose(synapses.w, expected, rtol=1e-12)
    listed = _run(tmp_path, "--help")
    assert listed.returncode == 0 and "scaled_static" in listed.stdout


def test_a_plugin_that_cannot_be_imported_is_named(tmp_path):
    _user_files(tmp_path)
    out = _run(tmp_path, "--cfg", "job", plugins="my_rules,no_such_module")
    assert out.returncode == 2
    assert "SPORE_KIT_PLUGINS='no_such_module': cannot be imported" in out.stderr
