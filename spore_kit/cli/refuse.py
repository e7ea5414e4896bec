"""The results commands' one-line refusals: a spore-kit error (an unreadable results file, a
bad checkpoint) or a missing file ends the command with one line naming it, exit status 2."""

from __future__ import annotations

import sys
from collections.abc import Callable

from spore_kit.errors import Error

__all__ = ["refusing"]


def refusing(prog: str, work: Callable[[], int]) -> int:
    """`work()`'s exit status, or 2 after one line on stderr if it raised such an error."""
    try:
        return work()
    except (Error, FileNotFoundError) as err:
        print(f"{prog}: {err}", file=sys.stderr)
        return 2
