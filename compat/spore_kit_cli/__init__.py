"""The command-line layer's old name: `spore_kit_cli.X` is `spore_kit.cli.X` (deprecated; removed in 0.2)."""

import importlib
import pkgutil
import sys
import warnings

import spore_kit.cli

warnings.warn("spore_kit_cli is now spore_kit.cli; the old name is removed in spore-kit 0.2", DeprecationWarning,
              stacklevel=2)
for _module in pkgutil.iter_modules(spore_kit.cli.__path__):
    sys.modules[f"{__name__}.{_module.name}"] = importlib.import_module(f"spore_kit.cli.{_module.name}")
    globals()[_module.name] = sys.modules[f"{__name__}.{_module.name}"]
