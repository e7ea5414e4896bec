# One neuron per window x window pixel block (128x32 / 8x8 = 16x4 = 64 for lane following).
defaults:
  - /schema/encoder/pooled@_here_
  - _self_

window: 8
