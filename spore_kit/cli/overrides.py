"""Command-line overrides checked before Hydra runs: its composition errors in spore-kit's form.

Hydra reports a misspelt option, a value of the wrong type or an unknown key with several
lines of internals and exit 1. `check` composes the config with the overrides first (every
value of a sweep once) and turns such a failure into one `Violation` (key, value, rule),
with "Did you mean" where a name is close and, for a key another option of its group has
(`task.vehicle`), the option that owns it.
"""

from __future__ import annotations

import dataclasses
import difflib
import re
from pathlib import Path

from hydra import compose, initialize_config_module
from hydra.core.override_parser.overrides_parser import OverridesParser
from hydra.errors import ConfigCompositionException, MissingConfigException

from spore_kit import registry
from spore_kit.compose import schema_name
from spore_kit.errors import Violation, choice_error

__all__ = ["check", "command_line_overrides"]

_TYPES = {"Float": "must be a number", "Integer": "must be an integer", "Boolean": "must be true or false"}


def command_line_overrides(argv: list[str]) -> list[str]:
    """The `key=value` arguments of a command line (not its flags, nor --cfg's argument)."""
    out, skip = [], False
    for arg in argv:
        if skip:
            skip = False
        elif arg in ("--cfg", "-c", "--package", "-p", "--config-name", "-cn", "--config-path", "-cp",
                     "--config-dir", "-cd", "--info", "-i"):  # fmt: skip
            skip = arg not in ("--info", "-i")
        elif not arg.startswith("-") and "=" in arg:
            out.append(arg)
    return out


def _combinations(overrides: list[str]) -> list[list[str]]:
    """Each override list that tries every value of every sweep once (the others at their first)."""
    parsed = OverridesParser.create().parse_overrides(overrides)
    firsts, swept = [], []
    for o in parsed:
        if not o.is_sweep_override():
            firsts.append(o.input_line)
            continue
        key, values = o.get_key_element(), [str(v) for v in o.sweep_string_iterator()]
        firsts.append(f"{key}={values[0]}")
        swept.append((len(firsts) - 1, key, values[1:]))
    combos = [firsts]
    for i, key, rest in swept:
        combos += [firsts[:i] + [f"{key}={v}"] + firsts[i + 1:] for v in rest]
    return combos


def _compose(overrides: list[str]):
    with initialize_config_module("spore_kit_conf", version_base="1.3"):
        return compose("config", overrides=overrides, return_hydra_config=True)


def _value_of(key: str, overrides: list[str]) -> str:
    for o in overrides:
        k, _, v = o.partition("=")
        if k.lstrip("+~") == key:
            return v
    return ""


def _unknown_key(key: str, overrides: list[str]) -> Violation:
    """`group.field` that the selected option of `group` lacks: who has it, or what is close."""
    group, _, field = key.partition(".")
    value = _value_of(key, overrides)
    options = registry.registered().get(group)
    if options is None:
        return Violation(key, value, "is not a key of spore-kit's config")
    others = [o for o in overrides if o.split("=", 1)[0].lstrip("+~") != key]
    try:
        composed = _compose(others)
        chosen = schema_name({group: dict(composed.get(group) or {})}, group, composed.hydra.runtime.choices.get(group))
    except Exception:  # the rest fails too: name the key only
        chosen = None
    owners = sorted(name for name, cls in options.items() if field in {f.name for f in dataclasses.fields(cls)})
    if chosen in options and owners:
        return Violation(key, value, f"belongs to {' or '.join(f'{group}={o}' for o in owners)}, not {group}={chosen}")
    fields = sorted(f.name for f in dataclasses.fields(options[chosen])) if chosen in options else []
    rule = f"is not a key of {group}={chosen}" if chosen else f"is not a key of {group}"
    close = difflib.get_close_matches(field, fields, n=1)
    return Violation(key, value, rule + (f". Did you mean {group}.{close[0]!r}?" if close else ""))


def explain(err: Exception, overrides: list[str]) -> Violation:
    """One violation for Hydra's composition error `err`."""
    text = str(err)
    if isinstance(err, MissingConfigException):
        found = re.search(r"Could not find '([^']+)/([^'/]+)'", text)
        listed = re.search(r"Available options in '[^']+':\n((?:\t.*\n?)+)", text)
        if found:
            group, name = found.groups()
            known = registry.registered().get(group, {})
            if name in known:  # a schema registered from code, with no YAML file of that name on the search path
                return Violation(group, name, f"is registered ({known[name].__module__}) but has no config: add "
                                              f"{group}/{name}.yaml with `defaults: [/schema/{group}/{name}@_here_]` "
                                              "to conf/ or to a folder on hydra.searchpath")  # fmt: skip
            choices = [c.strip() for c in listed.group(1).splitlines() if c.strip()] if listed else []
            return choice_error(group, name, choices)
    if isinstance(err, ConfigCompositionException):
        merging = re.match(r"Error merging override (\S+?)=(.*)", text)
        if merging:
            kind = re.search(r"converted to (\w+)", str(err.__cause__))
            rule = _TYPES.get(kind.group(1)) if kind else None
            return Violation(merging.group(1).lstrip("+~"), merging.group(2),
                             rule or str(err.__cause__).splitlines()[0])  # fmt: skip
        missing = re.match(r"Could not override '([^']+)'", text)
        if missing:
            return _unknown_key(missing.group(1), overrides)
    return Violation("overrides", " ".join(overrides), text.splitlines()[0])


def check(overrides: list[str]) -> list[Violation]:
    """Compose with `overrides` (every sweep value once); the first failure as a violation."""
    if not overrides:
        return []
    for override in overrides:
        key, _, value = override.partition("=")
        if key.lstrip("+") in ("hydra.run.dir", "hydra.sweep.dir") and Path(value).exists() and not Path(value).is_dir():
            return [Violation(key.lstrip("+"), value, "names a file, not a directory: give an output directory")]
    try:
        combos = _combinations(overrides)
    except Exception as err:  # Hydra's override grammar
        return [Violation("overrides", " ".join(overrides), str(err).splitlines()[0])]
    for combo in combos:
        try:
            _compose(combo)
        except (MissingConfigException, ConfigCompositionException) as err:
            return [explain(err, combo)]
    return []
