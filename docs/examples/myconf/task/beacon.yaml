# @package _global_
# The beacon task and the groups it needs: Poisson inputs at the frame's rates, one input
# neuron per rate, two readout groups.
defaults:
  - /schema/task/beacon@task
  - override /sensor: poisson
  - override /encoder: pooled
  - override /decoder: groups
  - override /synapse: spore_showcase
  - _self_
encoder:
  window: 1
network:
  n_motor: 4
  exploration:
    enabled: false
