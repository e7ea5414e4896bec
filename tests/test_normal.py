"""`sk_randn` on both devices: the standard normal law (moments, tails, KS), independence, seeds."""

from __future__ import annotations

import math

import numpy as np
import pytest
from brian2 import Network, NeuronGroup, ms

from spore_kit.runtime.normal import sk_randn

N = 400_000


def _draws(on_device, device: str, seed: int) -> np.ndarray:
    import brian2

    with on_device(device) as run:
        brian2.seed(seed)
        group = NeuronGroup(N, "x : 1", namespace={"sk_randn": sk_randn}, name="sk_normal_test")
        group.run_regularly("x = sk_randn()", dt=1 * ms)
        run(Network(group), 1 * ms)
        return np.array(group.x[:])


@pytest.mark.parametrize("device", ["runtime", "standalone"])
def test_sk_randn_is_standard_normal_and_seeded(on_device, device):
    x = _draws(on_device, device, seed=11)
    # each check within ~4 standard errors of its sampling distribution under N(0, 1)
    assert abs(x.mean()) < 4 / math.sqrt(N)
    assert abs(x.var() - 1) < 4 * math.sqrt(2 / N)
    assert abs(np.mean(x**4) - 3) < 4 * math.sqrt(96 / N)  # Var(x^4) = 105 - 9
    for k, mass in ((1, 0.682689492), (2, 0.954499736), (3.442619855899, 0.999423914)):  # incl. the ziggurat's tail
        inside = np.mean(np.abs(x) < k)
        assert abs(inside - mass) < 4 * math.sqrt(mass * (1 - mass) / N), k
    cdf = 0.5 * (1 + np.vectorize(math.erf)(np.sort(x) / math.sqrt(2)))
    ks = np.max(np.maximum(np.arange(1, N + 1) / N - cdf, cdf - np.arange(N) / N))
    assert ks < 1.95 / math.sqrt(N)  # Kolmogorov's 0.1% point
    for lag in (1, 2, 3, 4, 5, 256):  # across the standalone generator's four streams, within one, across batches
        assert abs(np.corrcoef(x[:-lag], x[lag:])[0, 1]) < 4 / math.sqrt(N), lag
    assert np.array_equal(x, _draws(on_device, device, seed=11))
    assert not np.array_equal(x, _draws(on_device, device, seed=12))
