# SPORE with the paper's lane-following settings (Sec. 3.1.2); the lane-following task selects it.
# The paper's constant-learning-rate control: task=lane_following synapse.anneal=false
defaults:
  - spore
  - _self_

tau_e: 2000.0          # episode length 2 s (lane following)
cp: 0.25               # the paper's medium prior
anneal: true           # d beta/dt = -lambda*beta every 10 min
anneal_lambda: 8.5e-5
anneal_interval: 600.0
