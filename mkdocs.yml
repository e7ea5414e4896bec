site_name: spore-kit
site_description: Biologically plausible plasticity rules on simulated robots in closed loop
docs_dir: docs
strict: true
theme:
  name: material
  features: [navigation.sections, navigation.top, content.code.copy, search.highlight]
nav:
  - Home: index.md
  - Getting started: getting-started.md
  - Your first learning curve: first-curve.md
  - Reproducing Kaiser et al. 2019:
      - Overview: reproducing.md
      - The comparison, every arm: reproducing/comparison.md
      - "Notebook: the reaching prior": notebooks/reaching_prior.md
      - "Notebook: lane annealing": notebooks/lane_annealing.md
  - Tasks:
      - Reaching: tasks/reaching.md
      - Lane following: tasks/lane_following.md
      - Pattern matching: tasks/pattern_matching.md
      - Labelled recordings: tasks/labelled_recording.md
      - Gymnasium environments: tasks/gym.md
  - Sweeps and clusters: sweeps.md
  - On a cluster: clusters.md
  - Gymnasium: gymnasium.md
  - Event cameras: event-cameras.md
  - The rules: rules.md
  - Extending: extending.md
  - Write a learning rule: tutorial-rule.md
  - Performance: performance.md
  - Troubleshooting: troubleshooting.md
  - Research notes: research-notes.md
  - Glossary: glossary.md
  - Reference:
      - Configuration: reference/configuration.md
      - Commands: reference/commands.md
      - Files: reference/files.md
      - Python API: reference/api.md
  - Changelog: changelog.md
hooks:
  - docs/hooks.py
exclude_docs: |
  hooks.py
  examples/
markdown_extensions:
  - admonition
  - tables
  - toc: {permalink: true}
  - pymdownx.superfences
  - pymdownx.highlight
  - pymdownx.snippets: {base_path: [docs/examples, .], check_paths: true}
plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          paths: [.]
          options: {show_source: false, show_root_heading: true, members_order: source, docstring_style: google,
                    show_signature_annotations: true, separate_signature: true, heading_level: 2}
validation:
  links: {not_found: warn, anchors: warn, absolute_links: warn, unrecognized_links: warn}
