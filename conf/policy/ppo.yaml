# The deep-RL anchor: PPO (stable-baselines3, extra [rl]) in the network's place, trained on the
# task's gymnasium environment (spore_kit/Reaching-v0 for task=reaching) for the run's duration;
# the same metrics table as the network's runs. stable-baselines3's defaults: measured on
# reaching in results/kaiser2019/ppo/ (docs/gymnasium.md).
defaults:
  - /schema/policy/ppo@_here_
  - _self_
