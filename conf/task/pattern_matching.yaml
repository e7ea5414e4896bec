# @package _global_
# The SPORE module's pattern-matching showcase as an open-loop task (no robot):
#   spore-kit task=pattern_matching duration=3600
# Network, neurons, synapse and reward normalisation are the showcase's (spore_nest_reference.md,
# "Examples"), so that it checks the rule apart from any robot: 50 inputs -> 20 neurons in 2
# readout groups, 2 parallel synapses per pair, initial theta ~ N(-0.5, 0.5).
defaults:
  - /schema/task/pattern_matching@task
  - override /sensor: poisson
  - override /encoder: pooled
  - override /decoder: groups
  - override /network: feedforward
  - override /synapse: spore_showcase   # the paper's rule settings for this task; synapse=<rule> replaces it
  - _self_

task:
  n_inputs: 50
  n_patterns: 2
encoder:
  window: 1            # one input neuron per rate
network:
  n_motor: 20
  synapses_per_pair: 2
  theta_init_mean: -0.5
  theta_init_std: 0.5
  theta_init_min: -2.0 # the rule's theta_min; N(-0.5, 0.5) reaches it with probability 1e-3
  motor:               # the showcase's hidden neurons: adaptive threshold towards 5 Hz
    dead_time: 5.0
    with_reset: false
    I_e: -3.0
    c_1: 0.0
    c_2: 1.0
    c_3: 1.0
    target_rate: 5.0
    target_adaptation_speed: 0.1
  exploration:
    enabled: false
reward_tau: 0.0        # the showcase delivers the reward unsmoothed ...
reward_norm_tau: 750.0 # ... divided by its running mean (50 s at 1 ms per 15 ms cycle)
