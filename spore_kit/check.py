"""The rule contract (`rules/base.py`) checked on a tiny closed loop, as gymnasium's `check_env`
checks an environment: `check_rule("NAME")` or `spore-kit-check synapse=NAME`.

Before anything is built: the declarations (names, exports, the frozen copy, the clock) and,
for a rule that learns w, a per-step code that writes no neuron's variable (its loop takes the
pairs in any order, vectorised). The loop is the pattern-matching task (50 inputs -> 20
neurons, no robot) for 2 s. The task is open loop, so its inputs do not depend on the rule,
and two runs that differ only in the delivered reward differ in their weights exactly when
the reward reaches the synapses. On each
device: theta and w are exported and finite, the weights learn, `frozen()` freezes them, the
counters only grow, the reward reaches the synapses, a checkpoint round trip (1 s, then resumed
to 2 s) is exact, and (standalone) the frozen copy and a sweep over the rule's parameters (but
those it declares `compiled`) recompile nothing: no object file of the rule's compiled project
is rebuilt. Each failure is one line naming what is wrong.
"""

from __future__ import annotations

import contextlib
import dataclasses
import logging
import math
import re
import tempfile
import traceback
from collections.abc import Iterator, Sequence
from pathlib import Path

import numpy as np
import pandas as pd

from spore_kit.errors import ConfigError
from spore_kit.results.files import METRICS, SYNAPSES, read_parquet
from spore_kit.rules.base import Rule
from spore_kit.rules.direct_weights import DirectWeights
from spore_kit.schema import Schema

__all__ = ["Problem", "check_rule", "TINY"]

# initial weights strong enough that the motor neurons fire, and so earn a reward, within 2 s
TINY = ("task=pattern_matching", "network.theta_init_mean=3", "network.theta_init_min=0", "duration=2",
        "metrics_bin=1", "snapshot_every=1", "progress=false", "seed=1")  # fmt: skip
DEVICES = ("runtime", "standalone")
_RESERVED = ("_pre", "_post")  # Brian2's suffixes for the pre and post neurons' variables
_RUN_VALUES = "a parameter is written into the code; return it from the rule's constants (run values)"


@dataclasses.dataclass(frozen=True)
class Problem:
    """One broken promise of the contract: which check, and what is wrong."""

    check: str
    message: str

    def __str__(self) -> str:
        return f"{self.check}: {self.message}"


def _declared(rule: Rule) -> Iterator[str]:
    """The variable names a rule declares by name (those of `DirectWeights` rules, its counters)."""
    yield from getattr(rule, "state", ())
    yield from getattr(rule, "shared_state", ())
    yield from rule.counters
    yield from rule.scratch


def static_problems(rule: object) -> Iterator[Problem]:
    """What the rule's declarations break, before anything is built."""
    if not (isinstance(rule, Rule) and isinstance(rule, Schema)):
        yield Problem("contract", f"{type(rule).__name__} is not a Rule schema (Schema and rules.base.Rule)")
        return
    for v in rule.check():
        yield Problem("defaults", f"its defaults are invalid: {v}")
    unknown = set(rule.compiled) - {f.name for f in dataclasses.fields(rule)}
    if unknown:
        yield Problem("compiled", f"names no parameter of the rule: {', '.join(sorted(unknown))}")
    if "w" not in rule.exports or not set(rule.exports) <= {"theta", "w"}:
        yield Problem("exports", f"must be ('w',) or ('theta', 'w'); got {rule.exports!r}")
    for name in _declared(rule):
        for suffix in _RESERVED:
            if name.endswith(suffix):
                yield Problem("names", f"variable {name!r} ends in {suffix!r}, which Brian2 reserves for the pre and "
                                       "post neurons' variables: rename it")  # fmt: skip
    if isinstance(rule, DirectWeights):
        for name in _written(rule.step_code(1)):
            if name.endswith(_RESERVED):
                yield Problem("writes", f"step_code writes {name!r}, a neuron's variable: the step's loop takes the "
                                        "pairs in any order, vectorised, so it writes only the pair's own and shared "
                                        "variables")  # fmt: skip
    frozen = rule.frozen()
    if type(frozen) is not type(rule):
        yield Problem("frozen", f"frozen() returns a {type(frozen).__name__}, not a {type(rule).__name__}")
    else:
        rates = {t: frozen.learning_rate(t) for t in (0.0, 1.0, 3600.0)}
        if any(r != 0 for r in rates.values()):
            yield Problem("frozen", f"frozen().learning_rate(t) must be 0; got {rates}")
    period = rule.update_period_ms
    if period is not None and not (isinstance(period, (int, float)) and period > 0):
        yield Problem("clock", f"update_period_ms must be None (every step) or > 0 ms; got {period!r}")
        return
    for v in list(rule.check_timing(1.0, 1.0, True))[:1]:  # the first: the others follow from it
        yield Problem("clock", f"the 1 ms step with 1 s checkpoints breaks its clock rules: {v}")


def _written(code: str) -> list[str]:
    """The variables that Brian2 `code` assigns to, statement by statement."""
    from brian2.parsing.statements import parse_statement

    return [parse_statement(line)[0] for line in code.splitlines() if line.strip() and not line.strip().startswith("#")]


def _error_line(err: BaseException, rule: Rule) -> str:
    """One line for a build or run failure, naming the cause where it is a known one."""
    text = f"{type(err).__name__}: {err}"
    full = "".join(traceback.format_exception(err))
    if "sk_export" in full:
        missing = [c for c in rule.counters if re.search(rf"\b{re.escape(c)}\b", full)]
        if missing:
            return f"counter {missing[0]!r} is not a variable of its synapse model (declare it there)"
    line, cause = text.splitlines()[0], err.__cause__
    if cause is not None and str(cause):
        line += f" ({type(cause).__name__}: {str(cause).splitlines()[0]})"
    return line[:300]


class _Slots(logging.Handler):
    """The standalone project slots the runs build in (from the loop's log)."""

    def __init__(self):
        super().__init__(logging.INFO)
        self.seen: list[str] = []

    def emit(self, record: logging.LogRecord) -> None:
        match = re.match(r"compiling the network's C\+\+ code in (\S+)", record.getMessage())
        if match:
            self.seen.append(match[1])


def _perturbed(rule: Rule) -> dict[str, float]:
    """Every float parameter of the rule but those it declares `compiled`, moved by 10% where
    its checks allow it: a sweep's second value."""
    moved: dict[str, float] = {}
    for f in dataclasses.fields(rule):
        value = getattr(rule, f.name)
        if f.name not in rule.compiled and isinstance(value, float) and value != 0 and math.isfinite(value):
            if not list(dataclasses.replace(rule, **moved, **{f.name: value * 1.1}).check()):
                moved[f.name] = value * 1.1
    return moved


def _tables(out: Path) -> tuple[pd.DataFrame, pd.DataFrame]:
    return read_parquet(out / METRICS), read_parquet(out / SYNAPSES)


class _Runs:
    """The tiny loop's runs on one device: each into its own folder, with the code key of the
    standalone project it built in (from the loop's log)."""

    def __init__(self, run, groups: dict, device: str, workdir: Path):
        self.run, self.groups, self.workdir = dataclasses.replace(run, device=device), groups, workdir
        self.slots = _Slots()
        self.built: dict[str, tuple[str, dict[str, float]]] = {}  # run name -> its project's code key, objects' mtimes

    def __call__(self, name: str, *, out: Path | None = None, **parts_and_changes) -> tuple[pd.DataFrame, pd.DataFrame]:
        from spore_kit.experiment import run_experiment
        from spore_kit.policies.learn import Learn

        parts = {**self.groups, "policy": Learn()}
        parts.update({k: v for k, v in parts_and_changes.items() if k in parts})
        changes = {k: v for k, v in parts_and_changes.items() if k not in parts}
        out = out or self.workdir / name
        run_experiment(dataclasses.replace(self.run, **changes), out_dir=out, **parts)
        if self.slots.seen:
            project = Path(self.slots.seen[-1])
            objects = {str(o.relative_to(project)): o.stat().st_mtime for o in project.rglob("*.o") if o.name != "main.o"}
            self.built[name] = re.sub(r"-\d+$", "", project.name), objects  # main.cpp holds the run's settings
        return _tables(out)

    def recompiled(self, name: str, since: str) -> bool:
        """Whether run `name` built another binary than run `since`, or recompiled part of it."""
        (key, objects), (first_key, first_objects) = self.built[name], self.built[since]
        return key != first_key or any(objects.get(o) != t for o, t in first_objects.items())

    @contextlib.contextmanager
    def logging_slots(self):
        logger = logging.getLogger("spore_kit.closed_loop")
        level = logger.level
        logger.addHandler(self.slots)
        logger.setLevel(logging.INFO)
        try:
            yield
        finally:
            logger.removeHandler(self.slots)
            logger.setLevel(level)


def device_problems(run, groups: dict, device: str, workdir: Path) -> Iterator[Problem]:
    """The contract's run-time checks on one device (see the module docstring)."""
    rule: Rule = groups["synapse"]
    runs = _Runs(run, groups, device, workdir)
    with runs.logging_slots():
        try:
            yield from (Problem(f"[{device}] {check}", message) for check, message in _run_checks(runs, rule, device))
        except Exception as err:  # noqa: BLE001 - the rule's code may fail in any way; say how, in one line
            yield Problem(f"[{device}] build", _error_line(err, rule))


def _run_checks(runs: _Runs, rule: Rule, device: str) -> Iterator[tuple[str, str]]:
    """(check, what is wrong) for each failure on the runs `runs` makes."""
    from spore_kit.policies.random import Random

    learns = any(rule.learning_rate(t) != 0 for t in (0.0, 1.0, 2.0))  # else a control (static): nothing to learn
    deltas: list[np.ndarray] = []
    metrics, synapses = runs("learn", synapse=_counting(rule, deltas), checkpoint_every=1.0)
    w = synapses.pivot_table(index=["pre", "post", "k"], columns="t_s", values="w")
    if not np.isfinite(synapses.w).all():
        yield "weights", f"{int((~np.isfinite(synapses.w)).sum())} exported w are not finite"
    elif learns and np.ptp(w.to_numpy(), axis=1).max() == 0:
        yield "learning", "no weight changed in 2 s of learning"
    if "theta" in rule.exports and not np.isfinite(synapses.theta).all():
        yield "theta", "exported theta are not finite"
    if "theta" not in rule.exports and not synapses.theta.isna().all():
        yield "theta", "a rule that exports no theta must leave it NaN"
    if any((d < 0).any() for d in deltas):
        yield "counters", f"{', '.join(rule.counters)}: a sum fell between two bins; counters only grow"
    rate = metrics[metrics.metric == "learning_rate"].set_index("t_s").value
    if not np.allclose(rate, [rule.learning_rate(t) for t in rate.index], rtol=1e-12, atol=0):
        yield "learning_rate", "the metrics' learning_rate is not learning_rate(t)"
    _, frozen = runs("frozen", policy=Random())
    if np.ptp(frozen.pivot_table(index=["pre", "post", "k"], columns="t_s", values="w").to_numpy(), axis=1).max() != 0:
        yield "frozen", "the weights of frozen() change"
    task = runs.groups["task"]
    # another reward from the first step on: the raw reward (0 until a group leads) in place of the
    # normalised one (its floor 0.02 until then), and a group's lead paid from half the carry
    _, other = runs("reward", task=dataclasses.replace(task, reward_threshold_hz=task.reward_threshold_hz / 2),
                    reward_norm_tau=0.0)  # fmt: skip
    if learns and other.w.equals(synapses.w):
        yield "reward", "the weights do not depend on the reward: reward_code's r is unused"
    runs("half", out=runs.workdir / "resumed", duration=1.0, checkpoint_every=1.0)
    _, resumed = runs("resumed", checkpoint_every=1.0, resume=True)
    if not resumed.reset_index(drop=True).equals(synapses.reset_index(drop=True)):
        yield "checkpoint", "1 s, checkpointed and resumed to 2 s, differs from 2 s straight"
    if device != "standalone":
        return
    if runs.recompiled("frozen", since="learn"):
        yield "run values", "frozen() compiles code of its own: " + _RUN_VALUES
    moved = _perturbed(rule)
    if moved and runs("sweep", synapse=dataclasses.replace(rule, **moved)) and runs.recompiled("sweep", since="resumed"):
        culprits = []
        for key, value in moved.items():  # which parameter: one at a time, each after a run of the rule itself
            runs(f"base_{key}")
            runs(f"sweep_{key}", synapse=dataclasses.replace(rule, **{key: value}))
            if runs.recompiled(f"sweep_{key}", since=f"base_{key}"):
                culprits.append(key)
        yield "run values", f"a sweep over {', '.join(culprits)} compiles code of its own: " + _RUN_VALUES


def _counting(rule: Rule, deltas: list[np.ndarray]) -> Rule:
    """The same rule, whose bin_metrics also records the counters' increase per bin in `deltas`."""

    class Counting(type(rule)):  # type: ignore[misc]
        def bin_metrics(self, delta):
            deltas.append(np.asarray(list(delta.values()), float))
            return super().bin_metrics(delta)

    Counting.__name__ = Counting.__qualname__ = type(rule).__name__
    return Counting(**{f.name: getattr(rule, f.name) for f in dataclasses.fields(rule)})


def check_rule(synapse: str | Rule, overrides: Sequence[str] = (), devices: Sequence[str] = DEVICES,
               workdir: str | Path | None = None) -> list[Problem]:  # fmt: skip
    """Every broken promise of `synapse=<synapse>` (a preset's name, or a rule's schema
    instance) with config `overrides` on the tiny loop; an empty list if it meets the contract."""
    from spore_kit.compose import compose

    try:
        run, groups = compose([*TINY, *([f"synapse={synapse}"] if isinstance(synapse, str) else []), *overrides])
    except ConfigError as err:
        return [Problem("config", str(v)) for v in err.violations]
    if not isinstance(synapse, str):
        groups["synapse"] = synapse
    problems = list(static_problems(groups["synapse"]))
    if problems:
        return problems
    with contextlib.ExitStack() as stack:
        root = Path(workdir) if workdir else Path(stack.enter_context(tempfile.TemporaryDirectory(prefix="spore-kit-check-")))
        for device in devices:
            problems += device_problems(run, groups, device, root / device)
    return problems
