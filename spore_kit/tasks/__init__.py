"""Closed-loop tasks: one module a task, each a typed config plus a pybullet environment."""
