"""The Brian2 devices a run may use, named apart from the back end that builds them
(`backend.py`), so that a run's schema is checked without importing Brian2."""

from typing import Literal, get_args

Device = Literal["runtime", "standalone"]
DEVICES = get_args(Device)
