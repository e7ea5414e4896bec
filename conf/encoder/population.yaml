# Gaussian receptive fields per observation dimension (sensor=observation): each value drives
# `fields` Poisson neurons. Ranges are the environment's; set low/high per dimension
# (task=gym sets CartPole-v1's).
defaults:
  - /schema/encoder/population@_here_
  - _self_

fields: 10
max_rate_hz: 100.0
