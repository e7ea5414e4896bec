"""Deprecated: the readers of collected sweeps are `spore_kit.results` (removed in spore-kit 0.2)."""

import warnings

from spore_kit.results import *  # noqa: F401,F403
from spore_kit.results import __all__  # noqa: F401

warnings.warn("spore_kit.sweeps is now spore_kit.results; the old name is removed in spore-kit 0.2", DeprecationWarning,
              stacklevel=2)
