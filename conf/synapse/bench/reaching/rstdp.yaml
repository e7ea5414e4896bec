# rstdp on reaching: its defaults but the learning rate lr = 1e-09, which the tuning protocol chose
# (best final gain over each seed's frozen initial network, x0.819, on seeds 100, 101:
# experiments/tune_rules.py, results/rules/tuning/reaching.md). Written by `python experiments/tune_rules.py presets`.
defaults:
  - /synapse/rstdp@_here_
  - _self_

lr: 1e-09
