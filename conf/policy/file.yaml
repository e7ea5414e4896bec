# Replay a snapshot of a run's synapses.parquet, frozen:
#   spore-kit policy=file policy.path=outputs/.../synapses.parquet policy.t_s=18000
defaults:
  - /schema/policy/file@_here_
  - _self_

path: ""         # required: a synapses.parquet
t_s: null        # snapshot time in s; null: the last snapshot
