"""Names of the implementations of each config group (synapse rule, task, sensor, ...).

A module registers its schema class with `@register(group, name)`; the CLI finds every module
of the package at start-up, so a new rule or task is one new file plus one config file.
"""

from __future__ import annotations

import importlib
import pkgutil

from spore_kit.errors import ConfigError, choice_error

__all__ = ["register", "lookup", "registered", "import_all"]

_REGISTRY: dict[str, dict[str, type]] = {}


def register(group: str, name: str):
    """Class decorator: `cls` implements `name` in config group `group`."""

    def deco(cls: type) -> type:
        _REGISTRY.setdefault(group, {})[name] = cls
        return cls

    return deco


def registered() -> dict[str, dict[str, type]]:
    """A copy of {group: {name: class}}."""
    return {g: dict(m) for g, m in _REGISTRY.items()}


def lookup(group: str, name: str) -> type:
    """The class registered as `name` in `group`.

    Raises:
        ConfigError: naming the group, the bad name and the close matches.
    """
    known = _REGISTRY.get(group, {})
    if name not in known:
        raise ConfigError([choice_error(group, name, known)])
    return known[name]


def import_all() -> None:
    """Import every module of spore_kit so that all `@register` decorators have run."""
    import spore_kit

    for info in pkgutil.walk_packages(spore_kit.__path__, prefix="spore_kit."):
        importlib.import_module(info.name)
