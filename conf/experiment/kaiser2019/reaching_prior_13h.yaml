# @package _global_
# Kaiser et al. 2019, Sec. 3.1.1: the strong prior c_p = 1 run on to 13 h ("prevented strong
# weights to form"), 4 trials, on the presets (task=reaching):
#   spore-kit -m +experiment=kaiser2019/reaching_prior_13h hydra/launcher=joblib hydra.launcher.n_jobs=2
# 4 jobs of ~4 min of one core each (the performance page's machine). Its reference: kaiser2019/random_policy.
defaults:
  - override /task: reaching

duration: 46800.0
snapshot_every: 3600.0
synapse:
  cp: 1.0

hydra:
  sweep:
    dir: multirun/kaiser2019/reaching_prior_13h
  sweeper:
    params:
      seed: range(4)
  callbacks:
    collect:
      snapshots: [0, 18000, 46800]
