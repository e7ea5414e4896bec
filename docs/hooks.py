"""MkDocs hooks: the pages generated at every build, so that they cannot drift from their source.

- `reference/configuration.md`: from the typed schemas (`spore_kit.cli.help.reference_markdown`,
  the source of `spore-kit --help`);
- `reproducing/comparison.md`: `results/kaiser2019/comparison.md`, which `spore-kit-reproduce` wrote;
- `changelog.md`: `CHANGELOG.md`;
- `reference/commands.md`: every command's `--help`;
- `tasks/<task>.md`: a page per registered task, from its module's docstring (observation,
  action, reward, resets, version history), its metrics and its preset `conf/task/<task>.yaml`;
- `notebooks/<name>.md`: each notebook executed on the committed results (nbclient, from its
  folder, as the tests run it) and rendered with its outputs (nbconvert's Markdown exporter);
- the figures under `results/` that the pages show, at their paths in the repository.

A page links a figure as `../results/...`, the path that resolves on GitHub from `docs/`; the
site publishes the figures at `results/...` beside the pages, so `on_page_markdown` drops one
`../` from those links.
"""

from __future__ import annotations

import inspect
import sys
from pathlib import Path

from mkdocs.structure.files import File

ROOT = Path(__file__).resolve().parents[1]
FIGURES = ["results/kaiser2019/headline.png", "results/kaiser2019/presets/*/report/*.png", "results/kaiser2019/ppo/report/*.png",
           "results/rules/report/*.png", "results/gym/*/report/*.png", "results/event_cameras/*/report/*_against.png"]


def task_page(name: str, cls: type) -> str:
    """A task's page: its module's docstring, what its tables score, and its preset."""
    doc = inspect.cleandoc(sys.modules[cls.__module__].__doc__ or "")
    first, _, body = doc.partition("\n\n")  # the first paragraph: "Title: what it is."
    title, _, lead = " ".join(first.split()).partition(": ")
    lines = [f"# {title}", "", f"`task={name}`: {lead or title}", "", body.strip(), "", "## Metrics", "",
             f"- Performance, the metric its curves and comparisons show: `{cls.performance}`"
             + (" (the mean over the episodes that ended in a bin, each counted once)" if cls.performance in cls.per_episode else ""),
             f"- Criterion: {_criterion(cls.performance, cls.criterion)}",
             "- Every task's tables also hold `reward_mean`, `events`, `motor_rate_hz`, `weak_synapses` and "
             "`active_fraction` per bin ([Getting started](../getting-started.md)).", ""]  # fmt: skip
    preset = ROOT / "conf" / "task" / f"{name}.yaml"
    if preset.exists():
        lines += ["## The preset", "", f"`spore-kit task={name}` composes `conf/task/{name}.yaml`: its defaults "
                  "and the evidence for each ([configuration reference](../reference/configuration.md) for every key).",
                  "", "```yaml", preset.read_text().strip(), "```", ""]  # fmt: skip
    return "\n".join(lines)


def _criterion(performance: str, criterion: tuple[float, float] | None) -> str:
    if criterion is None:
        return "none declared"
    level, over = criterion
    return f"`{performance}` of {level:g} or more per bin, " + (f"averaged over {over:g} s" if over else "in one bin")


NOTEBOOKS = ["reaching_prior", "lane_annealing"]  # notebooks/<name>.ipynb


def notebook_files(name: str, config) -> list[File]:
    """A notebook executed on the committed results, as a page with its outputs and their images."""
    import nbformat
    from nbclient import NotebookClient
    from nbconvert import MarkdownExporter

    nb = nbformat.read(ROOT / "notebooks" / f"{name}.ipynb", as_version=4)
    NotebookClient(nb, timeout=600, resources={"metadata": {"path": str(ROOT / "notebooks")}}).execute()
    body, resources = MarkdownExporter().from_notebook_node(nb, resources={"output_files_dir": f"{name}_files"})
    source = f"*Executed on the committed results when the site is built: `notebooks/{name}.ipynb`.*\n\n"
    files = [File.generated(config, f"notebooks/{name}.md", content=source + body)]
    files += [File.generated(config, f"notebooks/{path}", content=data) for path, data in resources["outputs"].items()]
    return files


COMMANDS = ["check", "collect", "report", "reproduce"]  # spore-kit-<name>: spore_kit.cli.<name>.main


def commands_page() -> str:
    """Every command's `--help`, as it prints it."""
    import contextlib
    import importlib
    import io

    lines = ["# Commands", "", "`spore-kit` composes and runs a job or a sweep; its `--help` lists the groups and every key",
             "of the command it follows (the [configuration reference](configuration.md) is the same). The other",
             "commands read what runs wrote. Each section is the command's own `--help`.", ""]  # fmt: skip
    for name in COMMANDS:
        out = io.StringIO()
        with contextlib.redirect_stdout(out), contextlib.suppress(SystemExit):
            importlib.import_module(f"spore_kit.cli.{name}").main(["--help"])
        lines += [f"## spore-kit-{name}", "", "```text", out.getvalue().replace(f"usage: {name}", f"usage: spore-kit-{name}").strip(),
                  "```", ""]  # fmt: skip
    return "\n".join(lines)


def on_files(files, config):
    from spore_kit import registry
    from spore_kit.cli.help import reference_markdown

    registry.import_all()
    pages = {
        "reference/configuration.md": reference_markdown(),
        "reproducing/comparison.md": (ROOT / "results/kaiser2019/comparison.md").read_text(),
        "changelog.md": (ROOT / "CHANGELOG.md").read_text(),
        "reference/commands.md": commands_page(),
    }
    for name, cls in sorted(registry.registered()["task"].items()):
        pages[f"tasks/{name}.md"] = task_page(name, cls)
    for uri, text in pages.items():
        files.append(File.generated(config, uri, content=text))
    for name in NOTEBOOKS:
        for file in notebook_files(name, config):
            files.append(file)
    for pattern in FIGURES:
        for path in sorted(ROOT.glob(pattern)):
            files.append(File.generated(config, path.relative_to(ROOT).as_posix(), abs_src_path=str(path)))
    return files


def on_page_markdown(markdown, page, config, files):
    """Links to `results/` as the site has them: one `../` fewer than from the repository's `docs/`."""
    depth = page.file.src_uri.count("/")
    return markdown.replace("](" + "../" * (depth + 1) + "results/", "](" + "../" * depth + "results/")
