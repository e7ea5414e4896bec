# R-max, the policy gradient of a stochastic spiking neuron (Fremaux et al. 2010; spore_kit/rules/rmax.py):
#   spore-kit task=reaching synapse=rmax synapse.eta=1e-7 synapse.baseline_tau=25
# The PSP and tau_e are SPORE's; the initial w is SPORE's map of the network's initial theta,
# and Wmax SPORE's largest weight. Not tuned for the tasks.
defaults:
  - /schema/synapse/rmax@_here_
  - _self_
