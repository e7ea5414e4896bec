"""A user's package of spore-kit plugins: a rule, a sensor and a task (docs/extending.md)."""
