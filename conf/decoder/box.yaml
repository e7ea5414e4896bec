# A Box action: per dimension an up and a down group, (a_+ - a_-)/scale_hz clipped to [-1, 1]
# and mapped onto the task's action box.
defaults:
  - /schema/decoder/box@_here_
  - _self_

n_dims: 1
