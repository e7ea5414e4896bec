# @package _global_
# Kaiser et al. 2019, Fig. 5: reaching under the three priors c_p = 0, 0.25, 1, 8 trials of 5 h
# each, on the presets (task=reaching):
#   spore-kit -m +experiment=kaiser2019/reaching_priors hydra/launcher=joblib hydra.launcher.n_jobs=2
# 24 jobs of ~6.5 min of one core each (this machine). Its reference: kaiser2019/random_policy.
# spore-kit-reproduce --run runs it with the others and writes the comparison and the figures.
defaults:
  - override /task: reaching

duration: 18000.0
snapshot_every: 3600.0

hydra:
  sweep:
    dir: multirun/kaiser2019/reaching_priors
  sweeper:
    params:
      synapse.cp: 0,0.25,1
      seed: range(8)
  callbacks:
    collect:
      snapshots: [0, 3600, 18000]   # the paper's weak-synapse counts at 0, 1 and 5 h
