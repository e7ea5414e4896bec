"""A precompiled header for the standalone project: a cold build in half the time.

Each of Brian2's ~50 code objects (and main.cpp, network.cpp, run.cpp) spends ~1 s of its
~1.2 s compile parsing the same headers (objects.h, <random>, <iostream>, ...). Those are
compiled once into `sk_pch.h.gch` (~2.4 s) and included first (`-include`), after which a
code object compiles in ~0.3 s. A cold reaching build takes ~15-19 s instead of ~35 s here
(docs/performance.md), an unchanged model's restart (main.cpp only) ~1 s less. The object code is
the same: byte-identical objects, but for an assert message's spelling of a header's path in
four. `synapses_classes.cpp` is compiled as Brian2 writes it (the header would add
<iostream>'s static initialiser to it), and `objects.cpp` too (the arrays' storage: 8.9 s of
its own code, nothing to gain), started first so that it overlaps the header's build. A
compiler that cannot use the file (another compiler, other flags) parses the header text
instead: slower, same result. The file is large (~45 MB per project slot).
"""

from __future__ import annotations

from pathlib import Path

__all__ = ["make_args", "write"]

HEADER = "sk_pch.h"
MAKEFILE = "sk_pch.mk"

# what every Brian2 2.9 code object includes after its own header, in its order
_HEADER_TEXT = "".join(
    f"#include {name}\n"
    for name in ('"objects.h"', '"brianlib/common_math.h"', '"brianlib/stdint_compat.h"',
                 "<cmath>", "<ctime>", "<iostream>", "<fstream>", "<climits>")  # fmt: skip
)

# read by make after Brian2's makefile, whose OBJS, H_SRCS and CXXFLAGS it uses
_MAKEFILE_TEXT = f"""\
SK_PCH_OBJS := $(filter-out synapses_classes.o objects.o,$(OBJS))
$(SK_PCH_OBJS): {HEADER}.gch
$(SK_PCH_OBJS): private CXXFLAGS += -include {HEADER}
{HEADER}.gch: {HEADER} $(H_SRCS) makefile
\t$(CXX) $(CXXFLAGS) -x c++-header $< -o $@
"""


def write(directory: str | Path) -> None:
    """Put the header and its make rules into the project (rewritten only if they changed,
    so that their file times do not trigger a rebuild)."""
    for name, text in ((HEADER, _HEADER_TEXT), (MAKEFILE, _MAKEFILE_TEXT)):
        path = Path(directory) / name
        if not path.exists() or path.read_text() != text:
            path.write_text(text)


def make_args() -> list[str]:
    """GNU make arguments that read Brian2's makefile and then the rules above, and start the
    longest file, objects.cpp, first (Brian2's order puts it last: a tail of ~8 s on one core)."""
    return ["-f", "makefile", "-f", MAKEFILE, "objects.o", "all"]
