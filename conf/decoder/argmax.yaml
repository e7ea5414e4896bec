# A Discrete action: the readout group (motor neuron i in group i mod n_actions) with the
# highest low-pass rate.
defaults:
  - /schema/decoder/argmax@_here_
  - _self_

n_actions: 2
