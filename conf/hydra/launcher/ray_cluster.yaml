# A Ray cluster through Hydra's Ray launcher (pip install "spore-kit[ray]"), for a lab without
# Slurm: start Ray on the machines (`ray start --head` on one, `ray start --address=HEAD:6379`
# on the others), then  spore-kit -m hydra/launcher=ray_cluster seed=0,1,2,3
# Every machine needs the same venv path and hydra.sweep.dir on a shared file system; the
# cluster guide (docs/clusters.md) says why. hydra/launcher=ray starts a Ray of its own instead.
defaults:
  - ray

ray:
  init:
    address: auto    # the running cluster (ray start; or RAY_ADDRESS)
    object_store_memory: null  # the cluster's own (the plugin sets one, which ray.init refuses when it connects)
  remote:
    num_cpus: 1      # a run is single-threaded: one core per job
