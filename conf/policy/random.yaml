# Reference policy: the seeded initial weights of policy=learn, frozen (learning off).
defaults:
  - /schema/policy/random@_here_
  - _self_
