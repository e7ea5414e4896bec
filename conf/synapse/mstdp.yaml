# MSTDP, reward-modulated STDP (Florian 2007; spore_kit/rules/mstdp.py):
#   spore-kit task=reaching synapse=mstdp synapse.gamma=1e-4
# Florian's values; the initial w is SPORE's map of the network's initial theta, and Wmax
# SPORE's largest weight. Not tuned for the tasks.
defaults:
  - /schema/synapse/mstdp@_here_
  - _self_
