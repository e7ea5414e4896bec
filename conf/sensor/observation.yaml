# The task's observation vector as it is, for encoder=population (task=gym's vector route).
defaults:
  - /schema/sensor/observation@_here_
  - _self_
