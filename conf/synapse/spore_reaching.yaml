# SPORE with the paper's reaching settings (Sec. 3.1.1, Table 1); the reaching task selects it.
# Another rule on the same task: task=reaching synapse=static (or any registered rule).
defaults:
  - spore
  - _self_

tau_e: 1000.0     # episode length 1 s (reaching)
cp: 0.25          # the paper sweeps 0, 0.25, 1
# c_g stays the module's 1 (the paper states none). Measured (docs/learning.md section 12):
# synapse.c_g=0.000001 gives the paper's order of the priors (last hour of 5 h, 4 seeds:
# c_p = 0: 89.6, 0.25: 35.4, 1: 20.2 reaches per 250 s; results/kaiser2019/tiny_gradient/).
