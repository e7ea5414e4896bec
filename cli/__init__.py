"""Command-line layer of spore-kit (installed as `spore_kit_cli`): Hydra entry points."""
