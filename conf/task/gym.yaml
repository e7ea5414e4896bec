# @package _global_
# Any gymnasium environment as a task:  spore-kit task=gym task.env_id=CartPole-v1
# Vector route (the default): the observation through Gaussian receptive fields; for the
# render route, task.observe=render sensor=dvs encoder=pooled (gray frames of the rgb_array render).
# A Box action space takes decoder=box decoder.n_dims=<dimensions>; a Discrete one of n actions
# decoder.n_actions=<n>. The values below are CartPole-v1's.
defaults:
  - /schema/task/gym@task
  - override /sensor: observation
  - override /encoder: population_cartpole  # another environment: encoder=population encoder.low=[..] encoder.high=[..]
  - override /decoder: argmax
  - override /network: feedforward
  - override /synapse: spore_gym   # learning from r - r_bar; synapse=<rule> replaces it
  - _self_

task:
  env_id: CartPole-v1
  env_steps: 1
  terminal_reward: -1.0  # CartPole's reward is 1 at every step: the fall is the only signal
control_dt: 20.0         # CartPole's 20 ms step (its tau): one environment step per control interval
# The reward the synapses learn from (docs/gymnasium.md): on seed 0 over 1200 s, the defaults
# (reward_tau 1 s, no baseline) left the episodes at 17-20 steps, the random policy's level
# (17.6); smoothing over 0.2 s (10 steps, the actions before a fall) and learning from r - r_bar
# (synapse=spore_gym: a 10 s running mean; CartPole's reward is 1 but for the falls) took them to 102.
reward_tau: 0.2
metrics_bin: 100.0
snapshot_every: 100.0
network:
  n_motor: 20
  synapses_per_pair: 1
  exploration:
    enabled: false
