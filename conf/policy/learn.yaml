# The network learns from its seeded random initial weights (network.theta_init_*).
defaults:
  - /schema/policy/learn@_here_
  - _self_
