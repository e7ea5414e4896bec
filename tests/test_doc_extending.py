"""The extending page's runnable blocks run as written, at a short duration (`doc_blocks`), and
the user's package really ran (a file of its own: the test workers take a file each)."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from doc_blocks import ROOT, run_page


@pytest.mark.slow
def test_the_extending_pages_blocks_run_the_users_package(tmp_path):
    run_page(ROOT / "docs" / "extending.md", tmp_path)
    runs = sorted(tmp_path.glob("outputs/*/*/.hydra/overrides.yaml"))
    # the user's rule really ran: the preset's w0 = 0.5 of SPORE's map
    half = next(r.parents[1] for r in runs if "synapse=half_weights" in r.read_text())
    synapses = pd.read_parquet(half / "synapses.parquet")
    np.testing.assert_allclose(synapses.w, np.where(synapses.theta >= 0, 0.5 * np.exp(synapses.theta - 3.0), 0.0),
                               rtol=1e-12)
    # the preset of a registered schema built Reaching with its values: 8x8 pixels + 16 axis neurons, 4 motors
    small = next(r.parents[1] for r in runs if "task=small_reaching" in r.read_text())
    synapses = pd.read_parquet(small / "synapses.parquet")
    assert synapses.pre.max() + 1 == 8 * 8 + 2 * 8 and synapses.post.max() + 1 == 4
    assert len(synapses[synapses.t_s == 0]) == 80 * 4 * 10
