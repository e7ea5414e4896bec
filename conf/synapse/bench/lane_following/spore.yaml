# The task's SPORE preset without its reward baseline (r itself, as the paper states it), so that
# spore and spore_baseline differ in the baseline alone here as on the other tasks.
defaults:
  - /synapse/spore_lane_following@_here_
  - _self_

baseline_tau: 0.0
