# Reward-modulated STDP, NEST's stdp_dopamine_synapse on the step grid (spore_kit/rules/rstdp.py):
#   spore-kit task=reaching synapse=rstdp
# NEST's defaults, except Wmax; the delivered reward is the dopamine rate (spikes per ms), b its
# baseline. Initial w: SPORE's map of the network's initial theta, so both rules start alike.
# Not tuned for the tasks: with NEST's Wmax = 200 weights hit 200 within 5 s on both tasks (10 s
# runs); in 200 s lane-following probes (Wmax 7.39) lr = 1e-2 and 1e-3 reset as often as random
# (13-19 per 50 s) and lr = 1e-4 settled in the left lane. A signed dopamine signal:
# reward_norm_tau=750 (mean delivered reward ~1) with b = 1, seed 0, 1200 s, lr = 1e-4, 1e-5, 1e-6:
# reaching 0-1 reaches per 300 s at every lr (frozen, lr = 0: 3 and 1.25 per 250 s on seeds 0, 1,
# as the random policy), lane following 0.8-3 s on the lane (frozen: 10.4 and 15.7 s, equal to
# synapse=static): learning makes both tasks worse than random at every lr tried.
defaults:
  - /schema/synapse/rstdp@_here_
  - _self_

Wmax: 7.39   # SPORE's largest weight, w0*exp(theta_max - theta0) = exp(2)
