"""The rule contract check (`spore_kit.check`, `spore-kit-check`): every registered rule meets
the contract on both devices, and rules broken in one way each are refused in one line that
names what is wrong."""

from __future__ import annotations

import dataclasses
import subprocess
import sys

import pytest

from spore_kit.check import check_rule
from spore_kit.registry import import_all, registered
from spore_kit.rules.eh import Eh
from spore_kit.rules.rmax import Rmax

import_all()
RULES = sorted(registered()["synapse"])


@pytest.mark.slow
@pytest.mark.parametrize("rule", RULES)
def test_every_registered_rule_meets_the_contract_on_both_devices(rule, tmp_path):
    assert [str(p) for p in check_rule(rule, workdir=tmp_path)] == []


@dataclasses.dataclass(frozen=True)
class ReservedName(Eh):
    state = ("act_post", "act_bar", "elig")  # Brian2 reads act_post as the post neuron's `act`


@dataclasses.dataclass(frozen=True)
class NeverFrozen(Rmax):
    def frozen(self):
        return self


@dataclasses.dataclass(frozen=True)
class NoWeights(Rmax):
    exports = ("theta",)


@dataclasses.dataclass(frozen=True)
class UndeclaredCounter(Rmax):
    counters = ("n_missing",)


@dataclasses.dataclass(frozen=True)
class FallingCounter(Rmax):
    state = ("elig", "n_down")
    counters = ("n_down",)

    def step_code(self, n):
        return super().step_code(n) + "\nn_down = n_down - 1"


@dataclasses.dataclass(frozen=True)
class DeafToReward(Rmax):
    def step_code(self, n):
        return super().step_code(n).replace("sk_eta*r*elig", "sk_eta*elig")


@dataclasses.dataclass(frozen=True)
class LiteralRate(Rmax):
    def step_code(self, n):
        return super().step_code(n).replace("sk_eta*r", f"{self.eta!r}*r")


@dataclasses.dataclass(frozen=True)
class WritesItsNeuron(Rmax):
    def step_code(self, n):
        return super().step_code(n) + "\nbap_post = 0"


@dataclasses.dataclass(frozen=True)
class OffTheGrid(Rmax):
    @property
    def update_period_ms(self):
        return 1.5


BROKEN = [  # (rule, the checks that refuse it, what their lines name)
    (ReservedName(eta=1e-4), ["names"], ["'act_post' ends in '_post'"]),
    (NeverFrozen(eta=1e-4), ["frozen"], ["learning_rate(t) must be 0"]),
    (NoWeights(eta=1e-4), ["exports"], ["('theta',)"]),
    (OffTheGrid(eta=1e-4), ["clock"], ["multiple of dt=1.0 ms"]),
    (WritesItsNeuron(eta=1e-4), ["writes"], ["step_code writes 'bap_post'"]),
    (UndeclaredCounter(eta=1e-4), ["[runtime] build"], ["counter 'n_missing' is not a variable"]),
    (FallingCounter(eta=1e-4), ["[runtime] counters"], ["n_down: a sum fell"]),
    (DeafToReward(eta=1e-4), ["[runtime] reward"], ["do not depend on the reward"]),
    (LiteralRate(eta=1e-4), ["[standalone] run values"] * 2, ["frozen() compiles code of its own",
                                                             "a sweep over eta compiles code of its own"]),
]


@pytest.mark.slow
@pytest.mark.parametrize("rule, checks, names", BROKEN, ids=[type(b[0]).__name__ for b in BROKEN])
def test_a_broken_rule_is_refused_in_one_line_naming_the_cause(rule, checks, names, tmp_path):
    devices = ("standalone",) if checks[0].startswith("[standalone]") else ("runtime",)
    problems = check_rule(rule, devices=devices, workdir=tmp_path)
    assert [p.check for p in problems] == checks, [str(p) for p in problems]
    for problem, name in zip(problems, names):
        assert name in problem.message and "\n" not in str(problem)


def test_the_command_refuses_a_rule_that_is_not_registered(tmp_path):
    out = subprocess.run([sys.executable, "-m", "spore_kit.cli.check", "synapse=nope"], cwd=tmp_path,
                         capture_output=True, text=True, timeout=300)  # fmt: skip
    assert out.returncode == 2
    assert out.stderr.strip().splitlines()[-1].startswith("spore-kit-check: synapse='nope': must be one of")
