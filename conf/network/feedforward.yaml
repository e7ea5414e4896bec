# All-to-all inputs -> 8 motor neurons with 10 parallel SPORE synapses per pair (paper).
# The paper does not list the motor neurons' parameters; these are the SPORE module
# examples' hidden neurons (dead time 5 ms, adaptive threshold towards 5 Hz, c = (0, 1, 1)).
defaults:
  - /schema/network/feedforward@_here_
  - _self_

n_motor: 8
synapses_per_pair: 10
theta_init_mean: 0.8
theta_init_std: 0.6
theta_init_min: 0.0
motor:
  dead_time: 5.0
  with_reset: false
  I_e: -3.0
  c_1: 0.0
  c_2: 1.0
  c_3: 1.0
  target_rate: 5.0
  target_adaptation_speed: 0.1
