# Reference policy: a hand-set map from every input neuron to the motors of the right action
# (the task's desired_action, the decoder's motors_for), frozen (learning off).
defaults:
  - /schema/policy/ideal@_here_
  - _self_

theta_on: 3.0    # w = exp(theta - 3) = 1 per synapse
theta_off: -2.0  # w = 0
