# Slurm through Hydra's submitit launcher (pip install "spore-kit[sweep]"): one job per
# array task, one core each (a run is single-threaded). Set the partition and time of your
# cluster: spore-kit -m hydra/launcher=slurm hydra.launcher.partition=cpu seed=0,1,2,3
# The cluster guide (docs/clusters.md) says which keys set account, QOS, time and setup.
defaults:
  - submitit_slurm

cpus_per_task: 1
tasks_per_node: 1
mem_gb: 2
timeout_min: 720       # a 5 h simulated trial takes well under an hour at >= 10x real time
array_parallelism: 64
signal_delay_s: 120    # Slurm sends SIGUSR2 this long before the time limit: the run stops at its next checkpoint
max_num_timeout: 3     # a job that hits its time limit is requeued (and resumes) up to 3 times
