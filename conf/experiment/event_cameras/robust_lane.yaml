# @package _global_
# How a learned lane-following policy survives a real event camera: the policy of as_stated/lane_following
# (the paper's settings, annealing on, seed 5, at 5 h: on the lane for the whole of its last hour; it
# steers through the paper's difference decoder, decoder.mode=difference) replayed frozen for 1000 s
# on 4 seeds per level of threshold mismatch (sensor.noise.threshold_sigma, ln units, C = 0.2):
#   spore-kit -m +experiment=event_cameras/robust_lane hydra/launcher=joblib hydra.launcher.n_jobs=2
# The shot-noise axis replaces the swept key on the command line (the path names the axis):
#   spore-kit -m +experiment=event_cameras/robust_lane sensor.noise.threshold_sigma=0 \
#       sensor.noise.shot_rate_hz=0,1,3,10,30,100 hydra.sweep.dir=multirun/event_cameras/robust_lane_shot ...
# 24 jobs of ~30 s of one core each (this machine). Run from the repository's root (policy.path).
defaults:
  - override /task: lane_following
  - override /policy: file

duration: 1000.0
snapshot_every: 1000.0
decoder:
  mode: difference   # the paper's settings, as the policy learned with (frozen: the rule's do not act)
synapse:
  baseline_tau: 0.0
  max_param_change: 40.0
policy:
  path: results/kaiser2019/as_stated/lane_following/snapshots.parquet
  job: 10         # annealing on, seed 5
  t_s: 18000.0    # after 5 h of learning

hydra:
  sweep:
    dir: multirun/event_cameras/robust_lane_mismatch
  sweeper:
    params:
      sensor.noise.threshold_sigma: 0,0.03,0.06,0.1,0.2,0.4
      seed: range(4)
  callbacks:
    collect:
      snapshots: []   # none: the weights are the policy file's
