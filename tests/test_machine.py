"""Compiled code is kept per machine target (`runtime.machine`): the compiler's own resolution
of the flags, so that nodes of two CPU types sharing a cache never load each other's binary.
Two targets are two real -march values compiled by the real compiler."""

from __future__ import annotations

import platform

import brian2
import pytest

from spore_kit.experiment import run_experiment
from spore_kit.runtime import backend
from spore_kit.runtime.machine import target

CXX = backend._compiler()
HASWELL, GENERIC = ("-w", "-O3", "-march=haswell"), ("-w", "-O3", "-march=x86-64")


def test_the_target_is_what_the_compiler_resolves_the_flags_to():
    native = target(CXX, ("-O3", "-march=native"))
    assert not native.startswith("native") and native == target(CXX, ("-w", "-march=native"))
    assert target(CXX, HASWELL).startswith("haswell-") and target(CXX, GENERIC).startswith("x86-64-")
    assert len({native, target(CXX, HASWELL), target(CXX, GENERIC)} - {native}) == 2  # haswell and generic differ
    assert target(CXX, ("-O3",)) == target(CXX, ("-O2",))  # no -march: one target, whatever else the flags say


def test_a_driver_that_resolves_nothing_falls_back_to_the_cpus_flags():
    assert target("no-such-compiler", ("-march=native",)).startswith(f"{platform.machine()}-")


@pytest.mark.slow
def test_two_targets_get_two_slots_and_never_share_one(compose_config, tmp_path):
    """A run under each target compiles into that target's folder; a second run under the first
    takes its slot again, and the cache holds no slot of one target inside the other's folder."""
    flags = brian2.prefs.codegen.cpp.extra_compile_args_gcc
    cache = tmp_path / "cache"
    run, groups = compose_config(["task=pattern_matching", "duration=0.2", "metrics_bin=0.1", "snapshot_every=0.1",
                                  "device=standalone", f"cache_dir={cache}", "progress=false"])  # fmt: skip
    try:
        for n, arch in enumerate((HASWELL, GENERIC, HASWELL)):
            brian2.prefs.codegen.cpp.extra_compile_args_gcc = list(arch)
            run_experiment(run, out_dir=tmp_path / f"run{n}", **groups)
    finally:
        brian2.prefs.codegen.cpp.extra_compile_args_gcc = flags
    folders = {p.name: sorted(s.name for s in p.iterdir()) for p in (cache / "standalone").iterdir()}
    assert sorted(folders) == sorted([target(CXX, HASWELL), target(CXX, GENERIC)])
    assert all(len(slots) == 1 and slots[0].endswith("-0") for slots in folders.values()), folders
    objects = {name: {p.name for p in (cache / "standalone" / name / slots[0]).rglob("*.o")} for name, slots in folders.items()}
    assert all(objects.values())  # each target compiled its own objects
