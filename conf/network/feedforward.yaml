# All-to-all inputs -> 8 motor neurons with 10 parallel SPORE synapses per pair (paper).
# The paper does not list the motor neurons' parameters. They are the SPORE module's
# poisson_dbl_exp_neuron defaults (PoissonDblExp: dead time 1 ms, reset on spike, rate
# 1.238*exp(0.25 V) Hz, no adaptive threshold), chosen by calibration (docs/research-notes.md, note 1):
# the SPORE examples' hidden neurons (adaptive threshold towards 5 Hz, speed 0.1, c = (0, 1, 1),
# no reset) wind E_sfa up to ~230 within 30 s under a strong policy, so that the motor
# neurons fall silent for ~450 s (E_sfa decays by 0.5 per s) and the ball stops for good.
defaults:
  - /schema/network/feedforward@_here_
  - _self_

n_motor: 8
synapses_per_pair: 10
theta_init_mean: 0.8
theta_init_std: 0.6
theta_init_min: 0.0
