# @package _global_
# The leaderboard's quick mode: every rule and task, one seed, 60 s per job (27 jobs):
#   spore-kit -m +experiment=rules/leaderboard_quick hydra/launcher=joblib hydra.launcher.n_jobs=2
# It checks that every cell runs and reports; its levels are not the leaderboard's.
defaults:
  - /experiment/rules/leaderboard
  - _self_

duration: 60.0
metrics_bin: 20.0
snapshot_every: 60.0

hydra:
  sweep:
    dir: multirun/rules/leaderboard_quick
  sweeper:
    params:
      seed: "0"
  callbacks:
    collect:
      snapshots: [0, 60]
