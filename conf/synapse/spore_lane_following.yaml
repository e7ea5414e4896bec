# SPORE for lane following (Sec. 3.1.2); the lane-following task selects it. The paper's
# settings, annealing on, plus two it does not state (docs/research-notes.md, notes 10-11):
# the synapses learn from r - r_bar, r_bar the delivered reward's running mean over 25 s (the
# paper's rewards are all positive, which reinforces whatever the walk drifts to), and the
# clip of c_g*g is 10 instead of the module's 40. With the steering decoder's ratio mode
# (conf/task/lane_following.yaml), the seeds that keep >= 60 s per episode through the last
# hour of 5 h (median last hour, s per episode; results/lane_hold, research note 13):
#   tuning seeds 100-107 chose it: the paper's settings 3 of 8 (38 s), this preset 6 of 8 (8797 s)
#   one change (the last two), tuning seeds 100-115, where this preset keeps 13 of 16 (1032 s):
#     beta annealed twice as fast 8, with T = 0.3 8, tau_g = 200 s 8, tau_g = 12.5 s 6, the clip
#     5 8, the baseline over 5 s 11 (5194 s; on 116-123 6 of 8 against 5), beta 2e-7 9, beta
#     5e-8 4, c_p = 0.5 14, c_g = 0.01 10, tau_e = 4 s 10, tau_g = 200 s clipped at 5 11; on 100-107,
#     where it keeps 7 of 8: the constant rate 4, T = 0.3 6, T 0.3 falling to 0.1 6, to 0.03 5,
#     c_p = 0.05 7
#   fresh seeds: the paper's settings 3 of 12 (1000-1011); this preset 7 of 12 (2000-2011, 77 s),
#     8 of 12 (3000-3011, 113 s), 7 of 12 (4000-4011, 126 s), 5 of 12 (5000-5011, 34 s), 6 of 12
#     (6000-6011, 48 s), 5 of 12 (7000-7011, 34 s); c_p = 0.05 5 of 12 (4000-4011); c_p = 0.5
#     6 of 12 (6000-6011) and 4 of 12 (7000-7011): 10 of 24 where this preset keeps 11, so it
#     stays an override; the baseline over 5 s 6 of 12 (4000-4011) and 10 of 12
#     (5000-5011): 16 of 24 where this preset keeps 12 (McNemar p = 0.39), so it stays an override
# The paper's settings:  task=lane_following decoder.mode=difference synapse.baseline_tau=0 synapse.max_param_change=40
# The paper's constant-learning-rate control:  ... synapse.anneal=false
defaults:
  - spore
  - _self_

tau_e: 2000.0          # episode length 2 s (lane following)
cp: 0.25               # the paper's medium prior
anneal: true           # d beta/dt = -lambda*beta every 10 min
anneal_lambda: 8.5e-5
anneal_interval: 600.0
baseline_tau: 25.0     # s, running mean r_bar of the reward (0: the paper's r itself)
max_param_change: 10.0 # clip of c_g*g (the module's 40)
