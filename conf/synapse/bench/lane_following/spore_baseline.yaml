# The task's SPORE preset, which has the reward baseline (Williams 1992; Kaiser et al. 2019's future work).
defaults:
  - /synapse/spore_lane_following@_here_
  - _self_
