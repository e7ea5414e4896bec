"""`spore-kit --help`: what it does, the groups and their options, and every key of the selected
options with its value, unit and meaning, read from the schema fields' comments.

`spore-kit task=lane_following --help` lists the keys of what that command would run. A key
typed as a `Literal` of names lists them.
"""

from __future__ import annotations

import ast
import dataclasses
import functools
import inspect
import io
import textwrap
import tokenize
import typing
from pathlib import Path

from spore_kit import registry
from spore_kit.compose import SCHEMA_KEY, schema_name
from spore_kit.run import Run

__all__ = ["help_text", "field_comments", "field_choices", "key_rows", "reference_markdown", "experiments"]

def field_comments(cls: type) -> dict[str, str]:
    """{field: its comment} of a dataclass and its bases: the comment token on the line of each
    annotated assignment of the class body (its first line, else its last; `# fmt:` markers aside)."""
    comments: dict[str, str] = {}
    for klass in reversed(cls.__mro__):
        if not dataclasses.is_dataclass(klass):
            continue
        try:
            source = textwrap.dedent(inspect.getsource(klass))
        except (OSError, TypeError):
            continue
        notes = {token.start[0]: token.string[1:].strip() for token in tokenize.generate_tokens(io.StringIO(source).readline)
                 if token.type == tokenize.COMMENT and not token.string[1:].strip().startswith("fmt:")}  # fmt: skip
        for node in ast.parse(source).body[0].body:
            if isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
                note = notes.get(node.lineno) or notes.get(node.end_lineno)
                if note:
                    comments[node.target.id] = note
    return comments


@functools.cache
def _hints(cls: type) -> dict[str, object]:
    """The schema's resolved annotations (its fields' types), once per class."""
    return typing.get_type_hints(cls)


def field_choices(cls: type, name: str) -> list[str] | None:
    """The names a field accepts, sorted, if it is typed as a `Literal` of them; None otherwise."""
    hint = _hints(cls)[name]
    return sorted(typing.get_args(hint)) if typing.get_origin(hint) is typing.Literal else None


def key_rows(cls: type, values: dict, prefix: str) -> list[tuple[str, object, str]]:
    """(key, value, its comment with its choices) per field of `cls` (nested schemas recursed),
    `values` overriding the defaults: the rows of `--help` and of the configuration reference."""
    rows = []
    comments = field_comments(cls)
    for field in dataclasses.fields(cls):
        value = values.get(field.name, field.default)
        nested = field.default_factory if field.default_factory is not dataclasses.MISSING else None
        if nested is not None and dataclasses.is_dataclass(nested) and (isinstance(value, dict) or value is dataclasses.MISSING):
            rows += key_rows(nested, value if isinstance(value, dict) else {}, f"{prefix}{field.name}.")
            continue
        text = comments.get(field.name, "")
        choices = field_choices(cls, field.name)
        if choices:
            text = f"{text} [{' | '.join(choices)}]".strip()
        rows.append((prefix + field.name, value, text))
    return rows


def _keys(cls: type, values: dict, prefix: str) -> list[str]:
    """One help line per field: key = value  # comment [choices]."""
    return [f"    {key} = {value!r}" + (f"    # {text}" if text else "") for key, value, text in key_rows(cls, values, prefix)]


def reference_markdown() -> str:
    """The configuration reference page: every registered option of every group, each key with
    its default, unit and meaning, from the same schemas and comments as `--help`."""
    groups = registry.registered()

    def table(rows) -> list[str]:
        cells = [f"| `{key}` | `{value!r}` | {text.replace('|', '&#124;')} |" for key, value, text in rows]
        return ["| key | default | unit, meaning [choices] |", "|---|---|---|", *cells, ""]

    lines = ["# Configuration reference", "",
             "Generated from the typed schemas at every build of these pages: the same source as "
             "`spore-kit --help`. The defaults are the schemas' own; a task preset (`task=reaching`, "
             "`task=lane_following`) sets the paper's values of the other groups, which "
             "`spore-kit task=NAME --help` and `spore-kit task=NAME --cfg job` print.", "",
             "## Top level", "", *table(key_rows(Run, {}, ""))]
    for group in sorted(groups):
        lines += [f"## `{group}`", ""]
        for name in sorted(groups[group]):
            cls = groups[group][name]
            doc = (inspect.getdoc(cls) or "").split("\n\n")[0].replace("\n", " ")
            lines += [f"### `{group}={name}`", "", doc, "", *table(key_rows(cls, {}, f"{group}."))]
    lines += ["## Experiment presets", "", "`spore-kit -m +experiment=NAME`:", "",
              *[f"- `{name}`" for name in experiments()], ""]
    return "\n".join(lines)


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
