# A preset of the user's rule: half of SPORE's weight scale.
defaults:
  - /schema/synapse/scaled_static@_here_
  - _self_
w0: 0.5
