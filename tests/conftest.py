"""Shared test set-up: the real Brian2 Cython target, fixed seeds, the real conf/ composed."""

from __future__ import annotations

import pytest

from spore_kit import backend


@pytest.fixture(autouse=True)
def brian_cython():
    """Every test runs on the Cython target with Brian2's and numpy's RNG seeded."""
    backend.configure("cython", seed=1234)
    yield
