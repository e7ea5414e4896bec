# @package _global_
# SPORE against the random policy on Pendulum-v1 (task=gym, vector route, a continuous
# torque through decoder=box), seed for seed:
#   spore-kit -m +experiment=gym/pendulum hydra/launcher=joblib hydra.launcher.n_jobs=2
# Its reward, -(angle^2 + 0.1 velocity^2 + 0.001 torque^2) per step, never ends an episode
# (200 steps each): terminal_reward 0. 20 ms per decision (at its own 50 ms, Brian2's standalone
# clocks part after 64 s: docs/troubleshooting.md).
defaults:
  - override /task: gym
  - override /encoder: population
  - override /decoder: box

task:
  env_id: Pendulum-v1
  terminal_reward: 0.0
encoder:  # cos and sin of the angle, the angular velocity (rad/s)
  low: [-1.0, -1.0, -8.0]
  high: [1.0, 1.0, 8.0]
control_dt: 20.0
duration: 3600.0
metrics_bin: 100.0
snapshot_every: 1800.0

hydra:
  sweep:
    dir: multirun/gym/pendulum
  sweeper:
    params:
      policy: learn,random
      seed: range(8)
  callbacks:
    collect:
      snapshots: [0, 3600]
