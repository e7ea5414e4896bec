# @package _global_
# SPORE against the random policy on MountainCar-v0 (task=gym, vector route), seed for seed:
#   spore-kit -m +experiment=gym/mountaincar hydra/launcher=joblib hydra.launcher.n_jobs=2
# Its reward is -1 per step until the car reaches the flag (at most 200 steps): the
# environment's reward unchanged (terminal_reward 0). 20 ms per decision.
defaults:
  - override /task: gym
  - override /encoder: population

task:
  env_id: MountainCar-v0
  terminal_reward: 0.0
encoder:  # position (m), velocity
  low: [-1.2, -0.07]
  high: [0.6, 0.07]
decoder:
  n_actions: 3
network:
  n_motor: 21
duration: 3600.0
metrics_bin: 100.0
snapshot_every: 1800.0

hydra:
  sweep:
    dir: multirun/gym/mountaincar
  sweeper:
    params:
      policy: learn,random
      seed: range(8)
  callbacks:
    collect:
      snapshots: [0, 3600]
