"""The documentation's runnable blocks: a fenced block after `<!-- runnable: OVERRIDES -->` in
the README or a page of docs/ runs as written, at a short duration: OVERRIDES are appended to
each `spore-kit` command of the block, and to `spore-kit-reproduce --run`."""

from __future__ import annotations

import dataclasses
import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
MARK = re.compile(r"<!-- runnable(?::\s*(.*?))?\s*-->\n```(\w+)[^\n]*\n(.*?)\n```", re.S)


@dataclasses.dataclass(frozen=True)
class Block:
    page: str
    language: str  # bash or python
    code: str
    overrides: str  # appended to each spore-kit command


def runnable_blocks(page: Path) -> list[Block]:
    return [Block(page.name, lang, code, overrides or "") for overrides, lang, code in MARK.findall(page.read_text())]


def _script(block: Block) -> str:
    """The block as a bash script whose spore-kit commands get the block's overrides."""
    extra = " ".join(shlex.quote(o) for o in shlex.split(block.overrides))
    return "\n".join([
        "set -euo pipefail",
        f"spore-kit() {{ command spore-kit \"$@\" {extra}; }}",
        f"spore-kit-reproduce() {{ if [[ \" $* \" == *' --run '* ]]; then command spore-kit-reproduce \"$@\" {extra};"
        " else command spore-kit-reproduce \"$@\"; fi; }",
        block.code, ""])


def run_page(page: Path, cwd: Path) -> None:
    """Run a page's runnable blocks in order, in `cwd` (with `docs/` of the repository in it)."""
    (cwd / "docs").symlink_to(ROOT / "docs")
    env = {**os.environ, "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}"}
    for block in runnable_blocks(page):
        if block.language == "python":
            command = [sys.executable, "-P", "-c", block.code]
        else:
            command = ["bash", "-c", _script(block)]
        out = subprocess.run(command, cwd=cwd, env=env, capture_output=True, text=True, timeout=1500)
        assert out.returncode == 0, f"{page.name}, block:\n{block.code}\n{out.stdout[-2000:]}{out.stderr[-4000:]}"


def runnable_pages() -> list[Path]:
    return [p for p in PAGES if runnable_blocks(p)]
