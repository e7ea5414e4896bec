# @package _global_
# The leaderboard's deep-RL anchor `rule=ppo`: PPO (stable-baselines3, extra [rl]) in the network's place,
# trained for the job's hour on reaching, a sweep of its own joined to the leaderboard's (docs/rules.md).
# Its synapse preset: conf/synapse/bench/reaching/ppo.yaml (the network is not run).
defaults:
  - override /policy: ppo
