"""Plasticity rules: one module a rule, each a typed parameter dataclass plus its Brian2 code."""
