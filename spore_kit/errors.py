"""Typed errors of spore-kit: one base class, narrow subclasses that say how to fix the problem."""

from __future__ import annotations

import difflib
from collections.abc import Iterable

__all__ = ["Error", "ConfigError", "BackendError", "NumericalError", "ResultsError", "WriteError", "Violation", "choice_error"]


class Error(Exception):
    """Base class of every error spore-kit raises on purpose."""


class BackendError(Error):
    """The simulator back end cannot run as asked (no compiler, unsupported device, ...)."""


class NumericalError(Error):
    """A state variable or the reward became NaN or infinite: the run stops, tables so far kept."""


class ResultsError(Error):
    """A results file (a sweep's table, snapshots or job records, a run's tables) cannot be read."""


class WriteError(Error):
    """A result file cannot be written (a full disk, a file-size limit, a read-only directory):
    the run stops, and every file written before stays whole (writes are atomic)."""


class Violation(tuple):
    """One broken rule of a configuration: (key, value, rule)."""

    def __new__(cls, key: str, value: object, rule: str) -> "Violation":
        return super().__new__(cls, (key, value, rule))

    def __str__(self) -> str:
        key, value, rule = self
        return f"{key}={value!r}: {rule}"


class ConfigError(Error):
    """A configuration breaks one or more rules; each is one line naming key, value and rule."""

    def __init__(self, violations: Iterable[Violation]):
        self.violations = list(violations)
        super().__init__("invalid configuration:\n" + "\n".join(f"  {v}" for v in self.violations))


def choice_error(key: str, value: str, choices: Iterable[str]) -> Violation:
    """A violation for a name outside a known set, with a 'Did you mean' hint (as Gymnasium does)."""
    choices = sorted(choices)
    rule = "must be one of " + ", ".join(repr(c) for c in choices)
    close = difflib.get_close_matches(str(value), choices, n=1)
    if close:
        rule += f". Did you mean {close[0]!r}?"
    return Violation(key, value, rule)
