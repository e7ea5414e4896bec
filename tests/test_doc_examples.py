"""Every runnable block of the README and the docs runs as written, at a short duration
(`doc_blocks`); the reproduction page's is `test_doc_reproduction.py`."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from doc_blocks import run_page, runnable_pages


@pytest.mark.slow
@pytest.mark.parametrize("page", [p for p in runnable_pages() if p.name != "reproducing.md"], ids=lambda p: p.name)
def test_the_runnable_blocks_run(page, tmp_path):
    run_page(page, tmp_path)
    if page.name == "extending.md":  # the user's rule really ran: the preset's w0 = 0.5 of SPORE's map
        runs = sorted(tmp_path.glob("outputs/*/*/.hydra/overrides.yaml"))
        half = next(r.parents[1] for r in runs if "synapse=half_weights" in r.read_text())
        synapses = pd.read_parquet(half / "synapses.parquet")
        np.testing.assert_allclose(synapses.w, np.where(synapses.theta >= 0, 0.5 * np.exp(synapses.theta - 3.0), 0.0),
                                   rtol=1e-12)


