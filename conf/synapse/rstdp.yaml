# Reward-modulated STDP, NEST's stdp_dopamine_synapse on the step grid (spore_kit/rules/rstdp.py):
#   spore-kit task=reaching synapse=rstdp
# NEST's defaults, except Wmax; the delivered reward is the dopamine rate (spikes per ms), b its
# baseline. Initial w: SPORE's map of the network's initial theta, so both rules start alike.
# Not tuned for the tasks yet (issue 14's comparison sweep): with NEST's Wmax = 200 weights hit
# 200 within 5 s on both tasks (10 s runs); in 200 s lane-following probes (Wmax 7.39) lr = 1e-2
# and 1e-3 reset as often as random (13-19 per 50 s) and lr = 1e-4 settled in the left lane.
defaults:
  - /schema/synapse/rstdp@_here_
  - _self_

Wmax: 7.39   # SPORE's largest weight, w0*exp(theta_max - theta0) = exp(2)
