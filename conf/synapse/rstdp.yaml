# Reward-modulated STDP, NEST's stdp_dopamine_synapse on the step grid (spore_kit/rules/rstdp.py):
#   spore-kit task=reaching synapse=rstdp
# NEST's defaults; the delivered reward is the dopamine rate (spikes per ms), b its baseline.
# Initial w: SPORE's map of the network's initial theta, so both rules start alike.
# Not tuned for the tasks yet (lr, Wmax against the tasks' reward scale: issue 14's comparison).
defaults:
  - /schema/synapse/rstdp@_here_
  - _self_
