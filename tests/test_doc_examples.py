"""Every runnable block of the docs' pages runs as written, at a short duration (`doc_blocks`);
the README's, the reproduction page's and the extending page's have files of their own
(`test_doc_readme.py`, `test_doc_reproduction.py`, `test_doc_extending.py`: the test workers
take a file each)."""

from __future__ import annotations

import pytest
from doc_blocks import run_page, runnable_pages

OWN_FILES = ("README.md", "reproducing.md", "extending.md")


@pytest.mark.slow
@pytest.mark.parametrize("page", [p for p in runnable_pages() if p.name not in OWN_FILES], ids=lambda p: p.name)
def test_the_runnable_blocks_run(page, tmp_path):
    run_page(page, tmp_path)
