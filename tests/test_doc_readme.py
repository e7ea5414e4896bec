"""The README's runnable blocks run as written, at a short duration (`doc_blocks`)."""

from __future__ import annotations

import pytest
from doc_blocks import ROOT, run_page


@pytest.mark.slow
def test_the_readmes_runnable_blocks_run(tmp_path):
    run_page(ROOT / "README.md", tmp_path)
