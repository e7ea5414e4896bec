# @package _global_
# Kaiser et al. 2019, Fig. 7: lane following with and without learning-rate annealing, 12 trials
# of 5 h each (the paper: 6), on the presets (task=lane_following):
#   spore-kit -m +experiment=kaiser2019/lane_annealing hydra/launcher=joblib hydra.launcher.n_jobs=2
# 24 jobs of ~4.5 min of one core each (this machine). Its reference: kaiser2019/random_policy.
defaults:
  - override /task: lane_following

duration: 18000.0
snapshot_every: 3600.0

hydra:
  sweep:
    dir: multirun/kaiser2019/lane_annealing
  sweeper:
    params:
      synapse.anneal: true,false
      seed: range(12)
  callbacks:
    collect:
      snapshots: [0, 3600, 14400, 18000]   # the paper's weak-synapse counts at 0, 1 and 4 h
