"""Names of the implementations of each config group (synapse rule, task, sensor, ...).

A module registers its schema class with `@register(group, name)`; the CLI finds every module
of the package at start-up, so a new rule or task is one new file plus one config file.
Modules of other packages (plugins) are imported too: those an installed distribution names
under the entry-point group `spore_kit.plugins` (`[project.entry-points."spore_kit.plugins"]
my_rules = "my_pkg.my_rules"`), and those listed, comma-separated, in the environment variable
`SPORE_KIT_PLUGINS` (any importable module, e.g. one on PYTHONPATH). Their config files join
with `hydra.searchpath`.
"""

from __future__ import annotations

import importlib
import importlib.metadata
import os
import pkgutil
import warnings

from spore_kit.errors import ConfigError, Violation, choice_error

__all__ = ["register", "contract", "contracts", "lookup", "name_of", "registered", "import_all", "PLUGIN_GROUP",
           "PLUGIN_ENV"]

PLUGIN_GROUP = "spore_kit.plugins"  # entry-point group: each entry names a module to import
PLUGIN_ENV = "SPORE_KIT_PLUGINS"  # comma-separated module names to import

_REGISTRY: dict[str, dict[str, type]] = {}
_CONTRACTS: dict[str, type] = {}


def contract(group: str):
    """Class decorator: `base` is the config side of `group`'s contract (in the group's `base.py`),
    which every class registered in the group subclasses."""

    def deco(base: type) -> type:
        _CONTRACTS[group] = base
        return base

    return deco


def contracts() -> dict[str, type]:
    """A copy of {group: its contract's config side}."""
    return dict(_CONTRACTS)


def register(group: str, name: str):
    """Class decorator: `cls` implements `name` in config group `group`. A class that does not
    subclass its group's contract is lent the contract's declared defaults, with a
    DeprecationWarning (required from spore-kit 0.2)."""

    def deco(cls: type) -> type:
        base = _CONTRACTS.get(group)
        if base is not None and not issubclass(cls, base):
            warnings.warn(f"{cls.__module__}.{cls.__qualname__} ({group}={name}) does not subclass "
                          f"{base.__module__}.{base.__qualname__}, its group's contract: subclass it (required from "
                          "spore-kit 0.2)", DeprecationWarning, stacklevel=2)  # fmt: skip
            for attr, value in vars(base).items():
                if not attr.startswith("_") and not hasattr(cls, attr):
                    setattr(cls, attr, value)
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


def name_of(group: str, cfg: object) -> str:
    """The name under which `cfg`'s class is registered in `group` (its class name if none)."""
    return next((name for name, cls in _REGISTRY.get(group, {}).items() if type(cfg) is cls), type(cfg).__name__)


def import_all() -> None:
    """Import every module of spore_kit and every plugin module, so that all `@register`
    decorators have run.

    Raises:
        ConfigError: a plugin module cannot be imported (naming where it was listed).
    """
    import spore_kit

    for info in pkgutil.walk_packages(spore_kit.__path__, prefix="spore_kit."):
        importlib.import_module(info.name)
    listed = [(f"entry point {e.name!r} of {e.dist.name if e.dist else '?'}", e.value)
              for e in importlib.metadata.entry_points(group=PLUGIN_GROUP)]  # fmt: skip
    listed += [(PLUGIN_ENV, name.strip()) for name in os.environ.get(PLUGIN_ENV, "").split(",") if name.strip()]
    for where, module in listed:
        try:
            importlib.import_module(module)
        except ImportError as err:
            raise ConfigError([Violation(where, module, f"cannot be imported ({err})")]) from err
