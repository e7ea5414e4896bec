# @package _global_
# SPORE against the random policy on Acrobot-v1 (task=gym, vector route), seed for seed:
#   spore-kit -m +experiment=gym/acrobot hydra/launcher=joblib hydra.launcher.n_jobs=2
# Its reward is -1 per step until the tip swings above the bar (the episode then ends; at most
# 500 steps): the environment's reward unchanged (terminal_reward 0). 20 ms per decision.
# Measured (results/gym/acrobot/): not above random at 8 seeds (last 15 min +22, p = 0.098).
defaults:
  - override /task: gym
  - override /encoder: population

task:
  env_id: Acrobot-v1
  terminal_reward: 0.0
encoder:  # cos and sin of both joint angles, then the two angular velocities (rad/s)
  low: [-1.0, -1.0, -1.0, -1.0, -12.57, -28.27]
  high: [1.0, 1.0, 1.0, 1.0, 12.57, 28.27]
decoder:
  n_actions: 3
network:
  n_motor: 21
control_dt: 20.0
duration: 3600.0
metrics_bin: 100.0
snapshot_every: 1800.0

hydra:
  sweep:
    dir: multirun/gym/acrobot
  sweeper:
    params:
      policy: learn,random
      seed: range(8)
  callbacks:
    collect:
      snapshots: [0, 3600]
