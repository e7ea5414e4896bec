"""The standalone project's precompiled header: built, valid for the code objects' flags, and
left alone by a rebuild of the same model, also from another environment."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import brian2.synapses
import numpy as np
from brian2 import Network, NeuronGroup, ms

from spore_kit.runtime import precompiled


def _build(on_device) -> tuple[Path, np.ndarray]:
    from spore_kit.runtime import backend

    with on_device("standalone") as run:
        group = NeuronGroup(3, "v : 1", name="sk_pch_test")
        group.run_regularly("v = v + i + 1", dt=1 * ms)
        run(Network(group), 4 * ms)
        return Path(backend.standalone_dir()), np.array(group.v[:])


def _make(directory: Path, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run(["make", *precompiled.make_args(), "-o", "make.deps", *args], cwd=directory,
                          capture_output=True, text=True)  # fmt: skip


def test_code_objects_compile_against_the_precompiled_header(on_device):
    directory, v = _build(on_device)
    np.testing.assert_array_equal(v, [4.0, 8.0, 12.0])
    gch = directory / f"{precompiled.HEADER}.gch"
    objects = sorted((directory / "code_objects").glob("*.o"))
    assert gch.stat().st_size > 1_000_000 and objects
    assert all(o.stat().st_mtime >= gch.stat().st_mtime for o in objects)
    # recompile one code object with the project's own rule and flags, -H listing the headers:
    # "!" marks a precompiled header gcc used (an unusable one would be parsed as text)
    source = objects[0].with_suffix(".cpp").relative_to(directory)
    cxx = os.environ.get("CXX", "g++")
    out = _make(directory, "-o", gch.name, "-W", str(source), str(source.with_suffix(".o")), f"CXX={cxx} -H")
    assert out.returncode == 0, out.stderr
    assert f"! ./{gch.name}" in out.stderr.splitlines()[0], out.stderr[:500]
    # the same model built again keeps its header (file times: no rebuild of the code objects)
    precompiled.write(directory)
    assert _make(directory, "-q", "-o", "main.o", "-o", "main").returncode == 0
    stamp = gch.stat().st_mtime_ns
    again, v_again = _build(on_device)
    assert again == directory and gch.stat().st_mtime_ns == stamp
    np.testing.assert_array_equal(v_again, v)


def test_another_environment_rebuilds_no_object_of_a_cached_project(on_device):
    """A project cached before this environment was installed: its makefile names no
    environment path, and the headers Brian2 copies in with the installed files' (later) times
    keep theirs, so the same model builds without compiling a code object again."""
    directory, v = _build(on_device)
    assert sys.prefix not in (directory / "makefile").read_text()
    installed = (Path(brian2.synapses.__file__).parent / "cspikequeue.cpp").stat().st_mtime
    built = installed - 86400  # the objects: a day before this environment's install
    for path in directory.rglob("*"):
        if path.is_file():
            os.utime(path, (built, built))
    header = directory / "brianlib" / "spikequeue.h"
    os.utime(header, (built - 60, built - 60))
    again, v_again = _build(on_device)
    assert again == directory and header.stat().st_mtime == built - 60
    objects = sorted((directory / "code_objects").glob("*.o"))
    assert objects and [o.name for o in objects if o.stat().st_mtime != built] == []
    np.testing.assert_array_equal(v_again, v)
