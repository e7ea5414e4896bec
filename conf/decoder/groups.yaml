# Readout groups: motor neuron i in group i mod n_groups; the action is each group's spike count.
defaults:
  - /schema/decoder/groups@_here_
  - _self_

n_groups: 2
