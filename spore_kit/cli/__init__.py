"""Command-line layer of spore-kit: Hydra entry points, one module per command."""
