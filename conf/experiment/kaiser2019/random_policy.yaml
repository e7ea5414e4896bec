# @package _global_
# The reference every Kaiser et al. 2019 experiment is measured against: each seed's initial
# network, frozen (policy=random), for an hour on both tasks:
#   spore-kit -m +experiment=kaiser2019/random_policy hydra/launcher=joblib hydra.launcher.n_jobs=2
# Seed n's random policy is seed n's initial network under learning, so that a learning run and
# its reference pair seed by seed. 24 jobs of ~25 s of one core each (the performance page's machine).
defaults:
  - override /policy: random

duration: 3600.0
snapshot_every: 3600.0

hydra:
  sweep:
    dir: multirun/kaiser2019/random_policy
  sweeper:
    params:
      task: reaching,lane_following
      seed: range(12)
  callbacks:
    collect:
      snapshots: [0]
