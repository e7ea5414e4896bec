"""A run's state as plain data: a JSON tree plus named numpy arrays, never a pickle.

`encode` turns a state (nested dicts, lists, tuples, scalars, strings, bytes, numpy arrays
and generators, pandas frames, and the loop's own objects by their attributes) into a tree
of JSON values whose arrays are replaced by references into a dict of arrays. `decode`
rebuilds it; an object's attributes are restored into the object of the same class that the
resumed run built (`into`), so a state file can set data but never choose code to run.
"""

from __future__ import annotations

import collections
import dataclasses
import inspect
from typing import Any

import numpy as np
import pandas as pd

__all__ = ["StateError", "encode", "decode"]

GENERATORS = ("PCG64", "PCG64DXSM", "MT19937", "Philox", "SFC64")  # numpy's bit generators, by name
_TAG = "__plain__"


class StateError(ValueError):
    """A state that cannot be encoded (an unsupported type) or decoded (a malformed tree)."""


def _class_name(obj: object) -> str:
    return f"{type(obj).__module__}.{type(obj).__qualname__}"


def encode(value: Any, arrays: dict[str, np.ndarray], path: str = "state") -> Any:
    """The JSON tree of `value`; its arrays are added to `arrays` under names derived from `path`."""
    if value is None or isinstance(value, (bool, int, float, str)):
        return value
    if isinstance(value, np.generic):
        return encode(np.asarray(value), arrays, path) | {"scalar": True}
    if isinstance(value, np.ndarray):
        if value.dtype.hasobject:
            raise StateError(f"{path}: arrays of Python objects cannot be stored")
        name = f"{path}#{len(arrays)}"
        arrays[name] = np.ascontiguousarray(value)
        return {_TAG: "array", "name": name}
    if isinstance(value, bytes):
        return encode(np.frombuffer(value, np.uint8), arrays, path) | {_TAG: "bytes"}
    if isinstance(value, np.random.Generator):
        state = value.bit_generator.state
        return {_TAG: "generator", "kind": state["bit_generator"], "state": encode(state, arrays, f"{path}.state")}
    if isinstance(value, pd.DataFrame):
        return {_TAG: "frame", "columns": [encode(c, arrays) for c in value.columns],
                "data": [encode(value[c].to_numpy(), arrays, f"{path}.{c}") for c in value.columns],
                "index": encode(value.index.to_numpy(), arrays, f"{path}.index")}  # fmt: skip
    if isinstance(value, collections.deque):
        return {_TAG: "deque", "items": [encode(v, arrays, f"{path}[{i}]") for i, v in enumerate(value)]}
    if isinstance(value, tuple):
        return {_TAG: "tuple", "items": [encode(v, arrays, f"{path}[{i}]") for i, v in enumerate(value)]}
    if isinstance(value, list):
        return [encode(v, arrays, f"{path}[{i}]") for i, v in enumerate(value)]
    if isinstance(value, dict):
        if all(isinstance(k, str) and k != _TAG for k in value):
            return {k: encode(v, arrays, f"{path}.{k}") for k, v in value.items()}
        return {_TAG: "dict", "items": [[encode(k, arrays), encode(v, arrays, f"{path}.{k}")] for k, v in value.items()]}
    if hasattr(value, "__dict__") and not (inspect.isclass(value) or inspect.isroutine(value) or inspect.ismodule(value)):
        return {_TAG: "object", "class": _class_name(value),
                "attrs": {k: encode(v, arrays, f"{path}.{k}") for k, v in vars(value).items()}}
    raise StateError(f"{path}: a {_class_name(value)} cannot be stored as plain data")


def decode(tree: Any, arrays, into: Any = None, path: str = "state") -> Any:
    """The value `encode` gave `tree` for; objects and generators are restored into the
    matching ones of `into` (the resumed run's own state, of the same shape)."""
    if tree is None or isinstance(tree, (bool, int, float, str)):
        return tree
    if isinstance(tree, list):
        return [decode(t, arrays, None, f"{path}[{i}]") for i, t in enumerate(tree)]
    if not isinstance(tree, dict):
        raise StateError(f"{path}: a {type(tree).__name__} is not part of a state")
    tag = tree.get(_TAG)
    if tag is None:
        targets = into if isinstance(into, dict) else {}
        return {k: decode(v, arrays, targets.get(k), f"{path}.{k}") for k, v in tree.items()}
    if tag in ("array", "bytes"):
        if tree["name"] not in arrays:
            raise StateError(f"{path}: its array {tree['name']!r} is missing")
        array = arrays[tree["name"]]
        if tag == "bytes":
            return array.tobytes()
        return array[()] if tree.get("scalar") else array
    if tag == "generator":
        if tree["kind"] not in GENERATORS:
            raise StateError(f"{path}: {tree['kind']!r} is not one of numpy's bit generators")
        generator = into if isinstance(into, np.random.Generator) else np.random.Generator(getattr(np.random, tree["kind"])())
        generator.bit_generator.state = decode(tree["state"], arrays, None, f"{path}.state")
        return generator
    if tag == "frame":
        columns = [decode(c, arrays) for c in tree["columns"]]
        data = [decode(d, arrays, None, f"{path}.{c}") for c, d in zip(columns, tree["data"])]
        return pd.DataFrame(dict(zip(columns, data)), columns=columns, index=decode(tree["index"], arrays))
    if tag in ("tuple", "deque"):
        items = [decode(t, arrays, None, f"{path}[{i}]") for i, t in enumerate(tree["items"])]
        return tuple(items) if tag == "tuple" else collections.deque(items)
    if tag == "dict":
        return {decode(k, arrays): decode(v, arrays, None, f"{path}.{k}") for k, v in tree["items"]}
    if tag == "object":
        if into is None or _class_name(into) != tree["class"]:
            found = "nothing" if into is None else _class_name(into)
            raise StateError(f"{path}: holds a {tree['class']}, the resumed run has {found} there")
        for name, attr in tree["attrs"].items():
            current = getattr(into, name, None)
            value = decode(attr, arrays, current, f"{path}.{name}")
            if _frozen(into):  # a configuration: the resumed run's must be the same
                if not _equal(current, value):
                    raise StateError(f"{path}.{name}: the resumed run's configuration differs")
                continue
            setattr(into, name, value)
        return into
    raise StateError(f"{path}: unknown entry {tag!r}")


def _frozen(obj: object) -> bool:
    return dataclasses.is_dataclass(obj) and type(obj).__dataclass_params__.frozen


def _equal(a: Any, b: Any) -> bool:
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        return np.array_equal(a, b)
    return a is b or bool(a == b)
