"""`spore-kit --help`: what it does, the groups and their options, and every key of the selected
options with its value, unit and meaning, read from the schema fields' comments.

`spore-kit task=lane_following --help` lists the keys of what that command would run. A str
key whose schema accepts only some names lists them (from the schema's own check).
"""

from __future__ import annotations

import dataclasses
import inspect
import re
from pathlib import Path

from spore_kit import registry
from spore_kit.compose import SCHEMA_KEY, schema_name
from spore_kit.errors import ConfigError
from spore_kit.experiment import Run

__all__ = ["help_text", "field_comments", "field_choices", "experiments"]

_FIELD = re.compile(r"^    (\w+)\s*:[^#]*#\s*(.+)$")
_CHOICES = re.compile(r"must be one of ((?:'[^']*'(?:, )?)+)")


def field_comments(cls: type) -> dict[str, str]:
    """{field: the comment on its line} of a dataclass and its bases."""
    comments: dict[str, str] = {}
    for klass in reversed(cls.__mro__):
        if dataclasses.is_dataclass(klass):
            try:
                source = inspect.getsource(klass)
            except (OSError, TypeError):
                continue
            comments.update(m.groups() for m in map(_FIELD.match, source.splitlines()) if m)
    return comments


def field_choices(cls: type, name: str) -> list[str] | None:
    """The names a str field accepts, if the schema's check restricts them ("must be one of")."""
    try:
        cls(**{name: "\0"})
    except ConfigError as err:
        for key, _, rule in err.violations:
            found = _CHOICES.search(rule) if key.split(".")[-1] == name else None
            if found:
                return re.findall(r"'([^']*)'", found.group(1))
    except Exception:
        return None
    return None


def _keys(cls: type, values: dict, prefix: str) -> list[str]:
    """One line per field: key = value, its comment, its choices (nested schemas recursed)."""
    lines = []
    comments = field_comments(cls)
    hints = {f.name: f for f in dataclasses.fields(cls)}
    for name, field in hints.items():
        value = values.get(name, field.default)
        nested = field.default_factory if field.default_factory is not dataclasses.MISSING else None
        if isinstance(value, dict) and nested is not None and dataclasses.is_dataclass(nested):
            lines += _keys(nested, value, f"{prefix}{name}.")
            continue
        text = comments.get(name, "")
        choices = field_choices(cls, name) if isinstance(value, str) else None
        if choices:
            text = f"{text} [{' | '.join(choices)}]".strip()
        lines.append(f"    {prefix + name} = {value!r}" + (f"    # {text}" if text else ""))
    return lines


def experiments() -> list[str]:
    """The experiment presets packaged under conf/experiment/, as `+experiment=` names."""
    from importlib.resources import files

    root = Path(str(files("spore_kit_conf") / "experiment"))
    return sorted(p.relative_to(root).with_suffix("").as_posix() for p in root.rglob("*.yaml"))


def help_text(overrides: list[str], usage: str) -> str:
    """The help page for the config that `overrides` compose (`usage`: the command's docstring)."""
    from hydra import compose, initialize_config_module
    from omegaconf import OmegaConf

    with initialize_config_module("spore_kit_conf", version_base="1.3"):
        cfg = compose("config", overrides=overrides, return_hydra_config=True)
    choices = {k: v for k, v in cfg.hydra.runtime.choices.items() if not k.startswith(("hydra/", "schema/"))}
    data = OmegaConf.to_container(cfg, resolve=False)
    groups = registry.registered()
    lines = [usage.strip(), "", "Config groups (group=option; * this command's choice; a task selects its settings of the others):"]
    for group in sorted(groups):
        options = " | ".join(f"{name}*" if name == choices.get(group) else name for name in sorted(groups[group]))
        lines.append(f"  {group}: {options}")
    lines += ["", "Experiment presets (spore-kit -m +experiment=NAME; spore-kit-reproduce --run runs the paper's):",
              "  " + " | ".join(experiments())]
    lines += ["", "Keys of this command's config (key = value  # unit, meaning [choices]):", "  top level:"]
    lines += _keys(Run, {k: v for k, v in data.items() if k not in groups and k != "hydra"}, "")
    for group in sorted(groups):
        name = schema_name(data, group, choices.get(group))
        if name in groups[group]:
            values = {k: v for k, v in (data.get(group) or {}).items() if k != SCHEMA_KEY}
            label = choices.get(group) if choices.get(group) == name else f"{choices.get(group)} (schema {name})"
            lines += [f"  {group}={label}:"] + _keys(groups[group][name], values, f"{group}.")
    lines += ["", "Also: --cfg job (the composed config), --hydra-help (Hydra's own options)."]
    return "\n".join(lines) + "\n"
