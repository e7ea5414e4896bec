# SPORE synapse with the parameters Kaiser et al. 2019 share across both tasks (Table
# "SPORE Parameters"); every other field keeps the NEST module's default (SporeRule).
# Per-task values (tau_e, cp, annealing) are set by the task's experiment config.
defaults:
  - /schema/synapse/spore@_here_
  - _self_

T: 0.1            # temperature
beta: 1.0e-7      # initial learning rate, per ms
tau_g: 50000.0    # integration time, 50 s
theta_min: -2.0
theta_max: 5.0
