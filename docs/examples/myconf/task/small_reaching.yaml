# @package _global_
# A preset of an existing schema: reaching with an 8x8 camera and 4 motor neurons.
defaults:
  - reaching
  - _self_
task:
  resolution: 8
network:
  n_motor: 4
