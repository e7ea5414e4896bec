# SPORE with the paper's reaching settings (Sec. 3.1.1, Table 1); the reaching task selects it.
# Another rule on the same task: task=reaching synapse=static (or any registered rule).
defaults:
  - spore
  - _self_

tau_e: 1000.0     # episode length 1 s (reaching)
cp: 0.25          # the paper sweeps 0, 0.25, 1
