"""The documentation stays true: the site builds strictly, the configuration reference covers
every key with its meaning, and the user-facing text carries no development history."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

from spore_kit import registry
from spore_kit.cli.help import key_rows

ROOT = Path(__file__).resolve().parents[1]
HISTORY = re.compile(r"\b(sessions?|issues?) #?\d+", re.I)


def test_the_site_builds_strictly(tmp_path):
    """`mkdocs build --strict`: a broken link, a missing page or snippet, or an API object
    that does not resolve fails it; the generated reference lists every registered option; the
    notebooks ran on the committed results with their default paths and drew their figures."""
    site = tmp_path / "site"
    env = {k: v for k, v in os.environ.items() if not k.startswith("SPORE_KIT_")}
    out = subprocess.run([sys.executable, "-P", "-m", "mkdocs", "build", "--strict", "-q", "-d", str(site)],
                         cwd=ROOT, env=env, capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stderr[-4000:]
    reference = (site / "reference" / "configuration" / "index.html").read_text()
    registry.import_all()
    for group, options in registry.registered().items():
        for name in options:
            assert f"{group}={name}" in reference, f"{group}={name} missing from the configuration reference"
    assert (site / "results" / "kaiser2019" / "headline.png").stat().st_size > 0
    for notebook, figures in (("reaching_prior", 3), ("lane_annealing", 2)):  # reaching: and the one trial
        assert len(list((site / "notebooks" / f"{notebook}_files").glob("*.png"))) >= figures, notebook
        page = (site / "notebooks" / notebook / "index.html").read_text()
        assert "runs in ../results/kaiser2019/presets/" in page, notebook


def test_the_reference_lists_every_key_that_help_lists():
    """`spore-kit --help` of commands that select every option of every group: each key it
    prints is in the generated configuration reference."""
    from spore_kit.compose import store_schemas
    from spore_kit.cli.help import help_text, reference_markdown

    store_schemas()  # what spore-kit does before --help
    reference = reference_markdown()
    commands = [[]] + [[f"{group}={name}"] for group, options in registry.registered().items() for name in options
                       if group not in ("task", "synapse")]  # a task selects its synapse preset
    commands += [[f"task={name}"] for name in registry.registered()["task"]]
    commands += [[f"synapse={name}"] for name in registry.registered()["synapse"]]
    keys = set()
    for overrides in commands:
        text = help_text(overrides, "usage")
        keys |= {m.group(1) for m in re.finditer(r"^    (\S+) = ", text, re.M)}
    assert len(keys) > 100
    missing = sorted(k for k in keys if f"`{k}`" not in reference)
    assert not missing, f"keys of --help missing from the reference: {missing}"


def test_every_key_has_a_meaning():
    """Every field of every registered schema carries a comment (unit and meaning), which
    `--help` and the configuration reference print."""
    registry.import_all()
    missing = [key for group, options in registry.registered().items() for cls in options.values()
               for key, _, text in key_rows(cls, {}, f"{group}.") if not text.strip() or text.startswith("[")]
    assert not missing, f"fields without a comment: {missing}"


def _user_text() -> list[Path]:
    """README, docs, changelog, configs, results' Markdown and the packages' sources (docstrings
    are the API reference and --help)."""
    files = [ROOT / "README.md", ROOT / "CHANGELOG.md", *(ROOT / "docs").rglob("*.md"), *(ROOT / "conf").rglob("*.yaml"),
             *(ROOT / "results").rglob("*.md"), *(ROOT / "spore_kit").rglob("*.py"), *(ROOT / "cli").rglob("*.py")]
    return [f for f in files if f.is_file()]


def test_the_user_facing_text_names_no_development_history():
    found = [f"{f.relative_to(ROOT)}: {m.group(0)}" for f in _user_text() for m in HISTORY.finditer(f.read_text())]
    assert not found, found


def test_the_readme_and_the_notes_stay_short():
    assert len((ROOT / "README.md").read_text()) <= 10_000
    assert (ROOT / "docs" / "research-notes.md").stat().st_size <= 25_000


def _table_rows(path: Path) -> list[list[str]]:
    return [[c.strip() for c in line.strip("|").split("|")] for line in path.read_text().splitlines()
            if line.startswith("| ") and not line.startswith("|---")]  # fmt: skip


def test_speed_figures_are_the_performance_tables():
    """Every speed the README and the pages quote is one of results/performance/'s tables (which
    the benchmarks wrote and the performance page includes); no other page quotes a speed."""
    perf = ROOT / "results" / "performance"
    outside = {row[0]: float(row[1].rstrip("x")) for row in _table_rows(perf / "from_outside.md")[1:]}
    loops = [v for k, v in outside.items() if "reaching" in k or "lane_following" in k]
    speed = f"{min(loops):.0f}-{max(loops):.0f}x faster than real time"
    sets = {row[0]: row[-1] for row in _table_rows(perf / "experiment_set.md") if row[-1].replace(".", "").isdigit()}
    whole, paper = sets["the whole reproduction"], next(v for k, v in sets.items() if k.startswith("Kaiser"))
    readme, index = (ROOT / "README.md").read_text(), (ROOT / "docs" / "index.md").read_text()
    for text in (" ".join(readme.split()), " ".join(index.split())):
        assert speed in text and f"the paper's 36 trials take {paper} h on 2 cores" in text
    assert f"({whole} h on 2 cores)" in readme
    assert f"{whole} h of wall time on 2 cores" in " ".join((ROOT / "docs" / "reproducing.md").read_text().split())
    quoted = re.compile(r"\b\d+(\.\d+)?x (real time|faster)")
    allowed = {"README.md": [f"{max(loops):.0f}x faster"], "index.md": [f"{max(loops):.0f}x faster"]}
    for page in [ROOT / "README.md", *(ROOT / "docs").glob("*.md")]:
        if page.name != "performance.md":
            found = [m.group(0) for m in quoted.finditer(" ".join(page.read_text().split()))]
            assert found == allowed.get(page.name, []), (page.name, found)


def test_every_relative_link_and_image_resolves_in_the_repository():
    """As GitHub renders them: every relative link and image of the README and docs/ names a file
    of the repository, but for the pages the site generates (docs/hooks.py), which GitHub lacks."""
    generated = {"reference/configuration.md", "reference/commands.md", "reproducing/comparison.md", "changelog.md"}
    pages = [ROOT / "README.md", *(ROOT / "docs").rglob("*.md")]
    link = re.compile(r"\]\(([^)\s]+)\)")
    broken = []
    for page in pages:
        if "examples" in page.parts:
            continue
        for target in link.findall(page.read_text()):
            path = target.split("#")[0]
            if not path or "://" in path or path.startswith("mailto:"):
                continue
            resolved = (page.parent / path).resolve()
            inside_docs = resolved.relative_to(ROOT / "docs").as_posix() if resolved.is_relative_to(ROOT / "docs") else None
            if inside_docs in generated or (inside_docs or "").startswith(("tasks/", "notebooks/")):
                continue
            if not resolved.exists():
                broken.append(f"{page.relative_to(ROOT)}: {target}")
    assert not broken, broken
