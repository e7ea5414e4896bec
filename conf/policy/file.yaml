# Replay a snapshot of a run's synapses.parquet, frozen (policy.learn=true: learning on from it):
#   spore-kit policy=file policy.path=outputs/.../synapses.parquet policy.t_s=18000
defaults:
  - /schema/policy/file@_here_
  - _self_

path: ""         # required: a synapses.parquet, or a collected snapshots.parquet with policy.job
t_s: null        # snapshot time in s; null: the last snapshot
job: null        # a collected snapshots.parquet (spore-kit-collect): the job to read
learn: false     # true: learning on from the snapshot
keep: 1.0        # < 1: a lesion study, only this fraction of synapses (the strongest) kept, the others retracted
