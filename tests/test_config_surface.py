"""The config surface, property-checked (hypothesis): overrides drawn from every key's type and
range, and outside them (wrong types, negative, zero, huge, non-finite, unknown names), are
either composed into a valid run or refused in spore-kit's form (`Violation`s, which the CLI
prints one per line with exit status 2); never another exception. A sample of the accepted
ones runs for 1 s from the command line."""

from __future__ import annotations

import dataclasses
import subprocess
import sys

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from spore_kit import registry
from spore_kit.compose import compose, store_schemas
from spore_kit.errors import ConfigError
from spore_kit.experiment import Run
from spore_kit_cli.help import key_rows
from spore_kit_cli.overrides import check

store_schemas()
GROUPS = registry.registered()
# every key of every option, with its default: (key, default, the group option it belongs to)
KEYS = [(key, value, None) for key, value, _ in key_rows(Run, {}, "")] + [
    (key, value, f"{group}={name}") for group, options in GROUPS.items() for name, cls in options.items()
    for key, value, _ in key_rows(cls, {}, f"{group}.") if not key.endswith("segments")]  # fmt: skip
SPECIAL = st.sampled_from(["-1", "0", "1e308", "nan", "inf", "-inf", "abc", "true", "null", "[]", "[1,2]", "''"])


def _text(value) -> st.SearchStrategy[str]:
    """Values of a key's own type, near and far from its default, or of another type."""
    if isinstance(value, bool):
        own = st.sampled_from(["true", "false"])
    elif isinstance(value, int):
        own = st.integers(-(2**40), 2**40).map(str)
    elif isinstance(value, float):
        own = st.floats(allow_nan=True, allow_infinity=True, width=64).map(repr).map(lambda t: t.replace("inf", "inf"))
    elif isinstance(value, str):
        own = st.sampled_from([value, value + "x", "", "none"])
    elif isinstance(value, list):
        own = st.lists(st.floats(-50, 50, allow_nan=False), max_size=6).map(lambda v: "[" + ",".join(map(repr, v)) + "]")
    else:
        own = st.just("null")
    return st.one_of(own, SPECIAL)


@st.composite
def overrides(draw) -> list[str]:
    chosen = draw(st.lists(st.sampled_from(KEYS), min_size=1, max_size=3, unique_by=lambda k: k[0]))
    out = []
    for key, value, option in chosen:
        if option is not None and not option.startswith(("task=", "synapse=")) and draw(st.booleans()):
            out.append(option)  # select the option the key belongs to, or not (a foreign key)
        out.append(f"{key}={draw(_text(value))}")
    if draw(st.booleans()):
        out.append(f"task={draw(st.sampled_from(sorted(GROUPS['task'])))}")
    return list(dict.fromkeys(out))


def _outcome(args: list[str]) -> str:
    """"refused" (spore-kit's one-line-per-violation form) or "accepted"; anything else raises."""
    if check(args):
        return "refused"
    try:
        compose(args)
    except ConfigError:
        return "refused"
    return "accepted"


@settings(max_examples=500, deadline=None, suppress_health_check=[HealthCheck.too_slow], derandomize=True)
@given(overrides())
def test_every_composition_is_valid_or_refused_in_one_line(args):
    assert _outcome(args) in ("refused", "accepted")


@pytest.mark.slow
@pytest.mark.parametrize("args", [["task.resolution=4"], ["synapse.cp=0.5", "seed=7"], ["task=lane_following",
                                  "decoder.tau_ms=1e3"]], ids=lambda a: " ".join(a))  # fmt: skip
def test_accepted_compositions_run_for_a_second(args, tmp_path):
    assert _outcome(args) == "accepted"
    cmd = [sys.executable, "-P", "-c", "from spore_kit_cli.main import main; main()", *args, "duration=1",
           "metrics_bin=0.5", "snapshot_every=0.5", "progress=false", f"hydra.run.dir={tmp_path}"]  # fmt: skip
    out = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stderr[-3000:]
