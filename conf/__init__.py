"""Hydra config groups of spore-kit (installed as `spore_kit_conf`)."""
