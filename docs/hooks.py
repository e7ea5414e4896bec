"""MkDocs hooks: the pages generated at every build, so that they cannot drift from their source.

- `reference/configuration.md`: from the typed schemas (`spore_kit.cli.help.reference_markdown`,
  the source of `spore-kit --help`);
- `reproducing/comparison.md`: `results/kaiser2019/comparison.md`, which `spore-kit-reproduce` wrote;
- `changelog.md`: `CHANGELOG.md`;
- the figures under `results/` that the pages show, at their paths in the repository.
"""

from __future__ import annotations

from pathlib import Path

from mkdocs.structure.files import File

ROOT = Path(__file__).resolve().parents[1]
FIGURES = ["results/kaiser2019/headline.png", "results/kaiser2019/presets/*/report/*.png", "results/kaiser2019/ppo/report/*.png",
           "results/rules/report/*.png", "results/gym/*/report/*.png", "results/event_cameras/*/report/*_against.png"]


def on_files(files, config):
    from spore_kit import registry
    from spore_kit.cli.help import reference_markdown

    registry.import_all()
    pages = {
        "reference/configuration.md": reference_markdown(),
        "reproducing/comparison.md": (ROOT / "results/kaiser2019/comparison.md").read_text(),
        "changelog.md": (ROOT / "CHANGELOG.md").read_text(),
    }
    for uri, text in pages.items():
        files.append(File.generated(config, uri, content=text))
    for pattern in FIGURES:
        for path in sorted(ROOT.glob(pattern)):
            files.append(File.generated(config, path.relative_to(ROOT).as_posix(), abs_src_path=str(path)))
    return files
