# SPORE for task=gym, which selects it: the paper's shared parameters (spore.yaml), learning
# from r - r_bar with r_bar the reward's 10 s running mean. CartPole's reward is 1 at every step
# but the falls; the dips carry the signal (docs/gymnasium.md, with conf/task/gym.yaml's
# reward_tau: on seed 0 over 1200 s, episodes 17.9 -> 102 steps; without, 17.5 -> 19.5).
defaults:
  - spore
  - _self_

baseline_tau: 10.0
