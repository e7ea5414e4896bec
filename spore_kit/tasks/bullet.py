"""pybullet, imported without the `pybullet build time: ...` line its C module prints on
stderr at import, which would open every command's output and log."""

from __future__ import annotations

import ctypes
import os
import sys

__all__ = ["pybullet"]


def _quiet_import():
    """Import pybullet with the process's stderr (file descriptor 2) sent to /dev/null."""
    sys.stderr.flush()
    saved, devnull = os.dup(2), os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, 2)
    try:
        import pybullet

        ctypes.CDLL(None).fflush(None)  # whatever C buffered goes nowhere too
    finally:
        os.dup2(saved, 2)
        os.close(saved)
        os.close(devnull)
    return pybullet


pybullet = sys.modules.get("pybullet") or _quiet_import()
