"""Base of the typed config dataclasses: type and range checks that run when a config is built.

Every config group (rule, neuron, network, task, ...) is a frozen dataclass deriving from
`Schema`; its `check()` yields one `Violation` per broken rule, and construction raises a
`ConfigError` listing all of them, so bad input fails before anything is simulated.
"""

from __future__ import annotations

import dataclasses
import math
import types
import typing
from collections.abc import Iterator

from spore_kit.errors import ConfigError, Violation, choice_error

__all__ = ["Schema", "build", "positive", "nonnegative", "finite", "ordered", "within", "is_multiple"]


def _type_ok(value: object, hint: object) -> bool:
    """True where `value` fits a plain annotation (bool, int, float, str, Literal, X | None)."""
    origin = typing.get_origin(hint)
    if origin is typing.Literal:
        return value in typing.get_args(hint)
    if origin in (typing.Union, types.UnionType):
        return any(_type_ok(value, h) for h in typing.get_args(hint))
    if hint is type(None):
        return value is None
    if hint is float:
        return isinstance(value, (int, float)) and not isinstance(value, bool)
    if hint is int:
        return isinstance(value, int) and not isinstance(value, bool)
    if hint in (bool, str):
        return isinstance(value, hint)
    if hint is list or typing.get_origin(hint) is list:
        args = typing.get_args(hint)
        return isinstance(value, (list, tuple)) and all(_type_ok(v, args[0]) for v in value) if args else isinstance(value, (list, tuple))
    return True  # nested schemas check themselves


@dataclasses.dataclass(frozen=True)
class Schema:
    """A typed, validated, immutable group of parameters."""

    def __post_init__(self) -> None:
        hints = typing.get_type_hints(type(self))
        wrong = [f.name for f in dataclasses.fields(self) if not _type_ok(getattr(self, f.name), hints[f.name])]
        choices = [n for n in wrong if typing.get_origin(hints[n]) is typing.Literal]  # a name outside a Literal's
        bad = [Violation(n, getattr(self, n), f"must be of type {_type_name(hints[n])}") for n in wrong if n not in choices]
        if not bad:  # the range rules too, with the choices (a check reads a choice only to compare it)
            bad = [choice_error(n, getattr(self, n), typing.get_args(hints[n])) for n in choices] + list(self.check())
        if bad:
            raise ConfigError(bad)

    def check(self) -> Iterator[Violation]:
        """Yield the violated range rules; subclasses extend it."""
        return iter(())


def _type_name(hint: object) -> str:
    if typing.get_origin(hint) is typing.Literal:
        return " | ".join(repr(a) for a in typing.get_args(hint))
    return getattr(hint, "__name__", str(hint))


def is_multiple(value: float, of: float) -> bool:
    """`value` is a whole multiple of `of` (to rounding): intervals on a step grid."""
    ratio = value / of
    if not math.isfinite(ratio):
        return False
    return math.isclose(ratio, round(ratio), rel_tol=0, abs_tol=1e-9 * max(1.0, ratio))


def _check(cfg: Schema, keys: tuple[str, ...], ok, rule: str) -> Iterator[Violation]:
    for key in keys:
        value = getattr(cfg, key)
        if not ok(value):
            yield Violation(key, value, rule)


def positive(cfg: Schema, *keys: str) -> Iterator[Violation]:
    """Each key must be a finite number > 0."""
    return _check(cfg, keys, lambda v: math.isfinite(v) and v > 0, "must be > 0")


def nonnegative(cfg: Schema, *keys: str) -> Iterator[Violation]:
    """Each key must be a finite number >= 0."""
    return _check(cfg, keys, lambda v: math.isfinite(v) and v >= 0, "must be >= 0")


def finite(cfg: Schema, *keys: str) -> Iterator[Violation]:
    """Each key must be a finite number."""
    return _check(cfg, keys, math.isfinite, "must be finite")


def within(cfg: Schema, key: str, low: float, high: float) -> Iterator[Violation]:
    """`low <= cfg.key <= high`."""
    return _check(cfg, (key,), lambda v: low <= v <= high, f"must be in [{low}, {high}]")


def ordered(cfg: Schema, low: str, high: str) -> Iterator[Violation]:
    """`cfg.low < cfg.high`, reported on the lower key."""
    if not getattr(cfg, low) < getattr(cfg, high):
        yield Violation(low, getattr(cfg, low), f"must be < {high}={getattr(cfg, high)!r}")


def build(cls: type[Schema], data: dict, prefix: str = "") -> Schema:
    """Build `cls` (and nested schemas) from a plain dict, reporting every violation at once.

    Keys are reported with `prefix` (e.g. "synapse.tau_e"); unknown keys are violations too.

    Raises:
        ConfigError: with one line per bad key (type, range, or unknown name).
    """
    fields = {f.name: f for f in dataclasses.fields(cls)}
    hints = typing.get_type_hints(cls)
    bad: list[Violation] = [
        Violation(prefix + key, value, f"is not a field of {cls.__name__}; known: {', '.join(fields)}")
        for key, value in data.items()
        if key not in fields
    ]
    kwargs: dict[str, object] = {}
    for key, value in data.items():
        if key not in fields:
            continue
        hint = hints[key]
        if isinstance(hint, type) and issubclass(hint, Schema):
            if not isinstance(value, dict):
                bad.append(Violation(prefix + key, value, f"must be a mapping of {hint.__name__} fields"))
                continue
            try:
                value = build(hint, value, prefix + key + ".")
            except ConfigError as err:
                bad.extend(err.violations)
                continue
        kwargs[key] = value
    if bad:
        raise ConfigError(bad)
    try:
        return cls(**kwargs)
    except ConfigError as err:
        raise ConfigError(Violation(prefix + k, v, r) for k, v, r in err.violations) from None
