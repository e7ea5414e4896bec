# @package _global_
# Learning under a real event camera's noise: reaching with c_p = 0 (the presets, 5 h, 4 seeds)
# through the ideal DVS and through v2e's default noise (sensor=dvs_v2e), seed against seed:
#   spore-kit -m +experiment=event_cameras/learning_v2e hydra/launcher=joblib hydra.launcher.n_jobs=2
# 8 jobs of ~6.5 min of one core each (this machine). The ideal camera's jobs are the presets'
# (results/kaiser2019/presets/reaching, c_p = 0), bit for bit.
defaults:
  - override /task: reaching

duration: 18000.0
snapshot_every: 3600.0
synapse:
  cp: 0.0

hydra:
  sweep:
    dir: multirun/event_cameras/learning_v2e
  sweeper:
    params:
      sensor: dvs,dvs_v2e
      seed: range(4)
  callbacks:
    collect:
      snapshots: [0, 3600, 18000]
