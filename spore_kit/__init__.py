"""spore-kit: biologically plausible plasticity rules on simulated robots, in closed loop."""

__version__ = "0.1.0"
