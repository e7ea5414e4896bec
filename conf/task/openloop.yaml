# Open loop: Poisson input spikes and a constant reward, no environment (the network alone).
defaults:
  - /schema/task/openloop@_here_
  - _self_

n_input: 288
input_rate_hz: 5.0
reward: 1.0
