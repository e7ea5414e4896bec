# @package _global_
# SPORE against the random policy on CartPole-v1 through task=gym (the vector route), seed for
# seed: 2 policies x 8 seeds x 1 h of simulated time (180 000 environment steps each):
#   spore-kit -m +experiment=gym/cartpole hydra/launcher=joblib hydra.launcher.n_jobs=2
# Seed n's random policy is seed n's initial network under learning. About 1 min per job.
defaults:
  - override /task: gym

duration: 3600.0
metrics_bin: 100.0
snapshot_every: 1800.0

hydra:
  sweep:
    dir: multirun/gym/cartpole
  sweeper:
    params:
      policy: learn,random
      seed: range(8)
  callbacks:
    collect:
      snapshots: [0, 3600]
