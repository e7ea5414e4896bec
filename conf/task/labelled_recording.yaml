# @package _global_
# Learning from a labelled recording, open loop: the pattern-matching task's readout and reward
# on recorded events (a run's events/, a tonic .npy, an AEDAT4 file; labels in its metadata):
#   spore-kit task=labelled_recording sensor.path=my_recording.npy decoder.n_groups=3 duration=600
# One input neuron per pixel; the showcase's rule settings, readout sizes and reward normalisation
# (task=pattern_matching), the default motor neurons: a starting point, not tuned for recordings.
defaults:
  - /schema/task/labelled_recording@task
  - override /sensor: recorded
  - override /encoder: pooled
  - override /decoder: groups
  - override /network: feedforward
  - override /synapse: spore_showcase
  - _self_

task:
  path: ${sensor.path}
encoder:
  window: 1            # one input neuron per pixel
network:
  n_motor: 20
  synapses_per_pair: 2
  theta_init_mean: -0.5
  theta_init_std: 0.5
  theta_init_min: -2.0
  exploration:
    enabled: false
reward_tau: 0.0
reward_norm_tau: 750.0
