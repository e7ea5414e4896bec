# One input neuron per band of image rows.
defaults:
  - /schema/encoder/rows@_here_
  - _self_
band: 4
