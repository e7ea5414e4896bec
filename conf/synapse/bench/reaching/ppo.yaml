# rule=ppo: PPO drives the task and the network is not run; the composed synapse group is SPORE's
# reaching preset, as for rule=random.
defaults:
  - /synapse/spore_reaching@_here_
  - _self_
