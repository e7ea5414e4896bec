# SPORE as in the SPORE module's pattern-matching showcase (spore_nest_reference.md, "Examples");
# the pattern_matching task selects it.
defaults:
  - spore
  - _self_

beta: 5.0e-8         # the module examples' learning rate (the robot tasks: the paper's 1e-7)
tau_e: 1000.0        # episode length 1 s
cp: 0.25             # prior N(0, 2^2): precision 1/4
mu: 0.0
