"""Shared test set-up: the real Brian2 Cython target, fixed seeds, the real conf/ composed."""

from __future__ import annotations

import pytest

from spore_kit.runtime import backend
from spore_kit.compose import compose

# The slowest test files, slowest first (seconds of one worker, measured in a clean clone
# with an empty cache): the workers take a file each in this order (--dist loadfile
# --no-loadscope-reorder), so the longest start first and both workers finish together.
SLOWEST_FIRST = ("test_signals.py", "test_faults.py", "test_check.py", "test_doc_examples.py", "test_lane_following.py",
                 "test_sweeps.py", "test_policies.py", "test_rules.py", "test_doc_reproduction.py", "test_spore_rule.py",
                 "test_results.py", "test_doc_extending.py", "test_cli.py", "test_collect.py", "test_checkpoint.py", "test_ppo.py")  # fmt: skip


def pytest_collection_modifyitems(items):
    rank = {name: i for i, name in enumerate(SLOWEST_FIRST)}
    items.sort(key=lambda item: rank.get(item.path.name, len(rank)))  # stable: the other files keep their order

@pytest.fixture(autouse=True)
def brian_cython():
    """Every test runs on the Cython target with Brian2's and numpy's RNG seeded."""
    backend.configure("cython", seed=1234)
    yield


@pytest.fixture
def compose_config():
    """The real conf/ composed with overrides, built into (Run, {group: dataclass})."""
    return compose


@pytest.fixture(scope="module")
def on_device(request):
    """Build inside `with on_device(device) as run:`, then `run(network, duration, environ)`
    (module-scoped, so that a module's fixture can build once for several tests).

    The standalone projects of a test file share ~/.cache/spore_kit/tests/<file>: make
    recompiles only the files a test changed (Brian2 rewrites a source only when its text
    changes), and an unchanged model not at all on the next test run. A file's tests run in one
    worker, one at a time (--dist loadfile). Read results inside the block.
    """
    import contextlib
    from pathlib import Path

    import brian2

    @contextlib.contextmanager
    def use(device: str):
        directory = Path.home() / ".cache" / "spore_kit" / "tests" / request.node.path.stem
        with backend.use_device(device, str(directory)):
            brian2.seed(1234)

            def run(net, duration, environ=None):
                net.run(duration, namespace={})
                if device == "standalone":
                    backend.build_standalone(run=True, environ=environ)

            yield run

    return use
