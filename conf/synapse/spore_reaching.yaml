# SPORE with the paper's reaching settings (Sec. 3.1.1, Table 1); the reaching task selects it.
# Another rule on the same task: task=reaching synapse=static (or any registered rule).
defaults:
  - spore
  - _self_

tau_e: 1000.0     # episode length 1 s (reaching)
cp: 0.25          # the paper sweeps 0, 0.25, 1
# The gradient scale c_g: the paper states none; the NEST module's default is 1
# (synapse.c_g=1 runs it). At c_g = 1 reaching does not learn (last hour of 5 h, c_p = 0:
# 26.6 +- 15.3 reaches per 250 s on 8 seeds, random 7.96; results/kaiser2019/as_stated/reaching).
# c_g = 1e-6 is the scale at which the three priors fall in the paper's order (8 seeds: c_p = 0:
# 87.6 +- 7.2, 0.25: 37.0 +- 3.8, 1: 19.6 +- 1.1; paper ~90, ~60, ~10;
# results/kaiser2019/presets/reaching; the scan over c_g: results/learning/reaching_gradient_scale).
c_g: 1.0e-6
