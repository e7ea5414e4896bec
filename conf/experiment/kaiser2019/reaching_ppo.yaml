# @package _global_
# The deep-RL anchor on reaching: PPO (policy=ppo, stable-baselines3's defaults, extra [rl]) on
# the same task, sensor and reward as the network, for the reaching arms' 5 h, 4 seeds:
#   spore-kit -m +experiment=kaiser2019/reaching_ppo hydra/launcher=joblib hydra.launcher.n_jobs=2
# 4 jobs of ~38 min of one core each (this machine: ~8x real time, the per-step policy call).
# Beside SPORE: results/kaiser2019/ppo/ (docs/gymnasium.md): in 5 h PPO's reward rises above the
# random policy's, its reaches stay below (1.7 +- 0.1 per 250 s in the last hour, random 7.6).
defaults:
  - override /task: reaching
  - override /policy: ppo

duration: 18000.0

hydra:
  sweep:
    dir: multirun/kaiser2019/reaching_ppo
  sweeper:
    params:
      seed: range(4)
