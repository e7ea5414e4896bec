"""The C++ and Cython that spore-kit adds to Brian2's generated code, from template files.

Every piece of generated code spore-kit writes is a Jinja template file, as Brian2's own are:
the code objects' loops in `templates/` (Brian2's templater, `vector_loops.py`) and the
functions' support code in `support_code/`, rendered here (`render`), with undefined names
refused. A function's support code is a file per device language: `NAME.cpp` for the
standalone device, `NAME.cython` for the runtime one.
"""

from __future__ import annotations

import functools
from pathlib import Path

import jinja2

__all__ = ["render"]

_FOLDER = Path(__file__).with_name("support_code")


@functools.cache
def _environment() -> jinja2.Environment:
    return jinja2.Environment(loader=jinja2.FileSystemLoader(_FOLDER), undefined=jinja2.StrictUndefined,
                              keep_trailing_newline=True, autoescape=False)  # fmt: skip


def render(template: str, /, **values) -> str:
    """The support code of `template` (a file of `support_code/`) with `values` filled in."""
    return _environment().get_template(template).render(**values)
