# MSTDPET, reward-modulated STDP with an eligibility trace (Florian 2007; spore_kit/rules/mstdpet.py):
#   spore-kit task=reaching synapse=mstdpet synapse.tau_z=500
# Florian's values (tau_z = 25 ms); the initial w is SPORE's map of the network's initial
# theta, and Wmax SPORE's largest weight. Not tuned for the tasks.
defaults:
  - /schema/synapse/mstdpet@_here_
  - _self_
