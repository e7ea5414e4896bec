# One neuron per pixel plus one per row and per column (16x16 + 2x16 = 288 for reaching).
defaults:
  - /schema/encoder/pixel_axis@_here_
  - _self_
