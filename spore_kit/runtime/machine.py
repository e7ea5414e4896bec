"""The machine compiled code is built for: the concrete target that the compiler resolves
`-march=native` (Brian2's default flag) to, so that a cache shared by nodes of several CPU types
(a cluster's home directory) keeps one slot per type and never loads a binary on a CPU that lacks
its instructions ("illegal instruction").

The target is read from the compiler driver itself (`-###`): gcc expands `-march=native` into
`-march=<cpu>` and one `-m<feature>` / `-mno-<feature>` per instruction set, clang into
`-target-cpu <cpu>` and `-target-feature +/-<feature>`. Where the driver says neither, the CPU's
own flags stand in (/proc/cpuinfo). Without `-march=native` among the flags the target is the
same on every machine, and so is the slot.
"""

from __future__ import annotations

import functools
import hashlib
import platform
import re
import subprocess
from pathlib import Path

__all__ = ["target"]

_ARCH_FLAGS = ("-march=", "-mcpu=", "-mtune=")


@functools.cache
def target(compiler: str, flags: tuple[str, ...]) -> str:
    """`<cpu>-<8 hex digits>` for code compiled by `compiler` with `flags`: the resolved CPU name
    and a hash of every instruction-set flag it implies, e.g. `znver3-5f0c1a2e`."""
    arch = [f for f in flags if f.startswith(_ARCH_FLAGS)]
    tokens = _driver_tokens(compiler, arch)
    cpu = next((v for k, v in zip(tokens, tokens[1:]) if k == "-target-cpu"), None)
    cpu = cpu or next((t.split("=", 1)[1] for t in tokens if t.startswith("-march=")), None)
    isa = [t for t in tokens if t.startswith("-m")]  # gcc: -march=, -mtune=, -m<feature>, -mno-<feature>
    isa += [v for k, v in zip(tokens, tokens[1:]) if k in ("-target-cpu", "-target-feature")]  # clang
    if cpu is None:  # the driver resolved nothing we can read: the CPU's own flags decide
        cpu, isa = platform.machine() or "cpu", [*arch, *_cpu_flags()]
    digest = hashlib.sha1(" ".join(isa).encode()).hexdigest()[:8]
    return f"{re.sub(r'[^A-Za-z0-9_.+-]', '_', cpu)}-{digest}"


def _driver_tokens(compiler: str, arch: list[str]) -> list[str]:
    """The compiler proper's arguments as the driver would pass them for `arch` (empty if it fails)."""
    try:
        out = subprocess.run([compiler, *arch, "-###", "-E", "-x", "c++", "/dev/null"], capture_output=True,
                             text=True, timeout=60)  # fmt: skip
    except (OSError, subprocess.SubprocessError):
        return []
    for line in out.stderr.splitlines():
        if "cc1" in line:  # gcc's cc1plus, clang's -cc1
            return [t.strip('"') for t in line.split()]
    return []


def _cpu_flags() -> list[str]:
    cpuinfo = Path("/proc/cpuinfo")
    if cpuinfo.exists():
        for line in cpuinfo.read_text().splitlines():
            if line.startswith(("flags", "Features")):
                return sorted(line.split(":", 1)[1].split())
    return [platform.processor()]
