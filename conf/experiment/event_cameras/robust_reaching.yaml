# @package _global_
# How a learned reaching policy survives a real event camera: the policy of presets/reaching
# (c_p = 0, seed 0, at 5 h: 107 reaches per 250 s in its last hour) replayed frozen for 1000 s
# on 4 seeds per level of threshold mismatch (sensor.noise.threshold_sigma, ln units, C = 0.2):
#   spore-kit -m +experiment=event_cameras/robust_reaching hydra/launcher=joblib hydra.launcher.n_jobs=2
# The shot-noise axis replaces the swept key on the command line (the path names the axis):
#   spore-kit -m +experiment=event_cameras/robust_reaching sensor.noise.threshold_sigma=0 \
#       sensor.noise.shot_rate_hz=0,1,3,10,30,100 hydra.sweep.dir=multirun/event_cameras/robust_reaching_shot ...
# 24 jobs of ~30 s of one core each (this machine). Run from the repository's root (policy.path).
defaults:
  - override /task: reaching
  - override /policy: file

duration: 1000.0
snapshot_every: 1000.0
policy:
  path: results/kaiser2019/presets/reaching/snapshots.parquet
  job: 0          # c_p = 0, seed 0
  t_s: 18000.0    # after 5 h of learning

hydra:
  sweep:
    dir: multirun/event_cameras/robust_reaching_mismatch
  sweeper:
    params:
      sensor.noise.threshold_sigma: 0,0.03,0.06,0.1,0.2,0.4
      seed: range(4)
  callbacks:
    collect:
      snapshots: []   # none: the weights are the policy file's
