"""A run's state as plain data (runtime/plain_state.py): every kind the loop holds comes back
equal, objects are restored into the resumed run's own, and nothing else is accepted."""

from __future__ import annotations

import collections
import dataclasses

import numpy as np
import pandas as pd
import pytest

from spore_kit.runtime.plain_state import StateError, decode, encode


@dataclasses.dataclass(frozen=True)
class Config:
    gain: float = 1.0


class Filter:
    def __init__(self, cfg: Config):
        self.cfg, self.value, self.rng = cfg, 0.0, np.random.default_rng(0)


def _round_trip(value, into=None):
    arrays = {}
    tree = encode(value, arrays)
    assert all(not a.dtype.hasobject for a in arrays.values())
    return decode(tree, arrays, into)


def test_every_kind_comes_back_equal():
    rng = np.random.default_rng(7)
    rng.random(3)
    state = {"n": 3, "t": 0.1, "none": None, "name": "x", "flag": True, "nan": float("nan"), "big": 2**70,
             "array": np.arange(6, dtype=np.float32).reshape(2, 3), "scalar": np.float64(2.5), "bytes": b"\x00\x01bullet",
             "tuple": (1, "a", np.int64(4)), "deque": collections.deque([np.ones(2)]), "keys": {1: "one", (2, 3): "pair"},
             "frame": pd.DataFrame({"t_s": [0.0, 1.0], "pre": np.array([1, 2], np.int32)}, index=[5, 6]),
             "rng": rng, "rows": [("reaches", 1.0, 2.0)]}  # fmt: skip
    back = _round_trip(state)
    assert back["rng"].random() == rng.random()  # the generator continues where it was
    pd.testing.assert_frame_equal(back["frame"], state["frame"])
    np.testing.assert_array_equal(back["array"], state["array"])
    assert back["array"].dtype == np.float32 and back["scalar"] == 2.5 and back["bytes"] == state["bytes"]
    assert back["tuple"] == (1, "a", 4) and back["keys"] == state["keys"] and back["big"] == 2**70
    assert back["rows"] == [("reaches", 1.0, 2.0)] and np.isnan(back["nan"]) and back["none"] is None
    assert isinstance(back["deque"], collections.deque) and np.array_equal(back["deque"][0], np.ones(2))


def test_an_object_is_restored_into_the_resumed_runs_own():
    saved = Filter(Config())
    saved.value = 4.0
    saved.rng.random(5)
    fresh = Filter(Config())
    restored = _round_trip({"filter": saved}, into={"filter": fresh})["filter"]
    assert restored is fresh and fresh.value == 4.0 and fresh.rng.random() == saved.rng.random()


def test_a_state_that_does_not_fit_is_refused():
    with pytest.raises(StateError, match=r"state.filter: holds a .*Filter, the resumed run has nothing there"):
        _round_trip({"filter": Filter(Config())}, into={})
    with pytest.raises(StateError, match=r"state.filter.cfg.gain: the resumed run's configuration differs"):
        _round_trip({"filter": Filter(Config(gain=2.0))}, into={"filter": Filter(Config())})
    with pytest.raises(StateError, match="arrays of Python objects cannot be stored"):
        encode({"a": np.array([object()])}, {})
    with pytest.raises(StateError, match="cannot be stored as plain data"):
        encode({"f": len}, {})
    arrays = {}
    tree = encode({"rng": np.random.default_rng(0)}, arrays)
    tree["rng"]["kind"] = "os.system"
    with pytest.raises(StateError, match="is not one of numpy's bit generators"):
        decode(tree, arrays)
