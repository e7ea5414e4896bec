# spore-kit: a run composes a synapse rule, a network and a task; override any key on the
# command line (spore-kit synapse.cp=0.25 duration=60), sweep with -m.
defaults:
  - root_schema
  - synapse: spore
  - network: feedforward
  - task: openloop
  - _self_

duration: 20.0      # simulated seconds
seed: 0             # seeds every random number: Brian2, numpy, the task
dt: 1.0             # network time step, ms (the paper's NEST resolution)
snapshot_every: 10.0  # simulated seconds between synapse snapshots

hydra:
  run:
    dir: outputs/${now:%Y-%m-%d}/${now:%H-%M-%S}
  sweep:
    dir: multirun/${now:%Y-%m-%d}/${now:%H-%M-%S}
    subdir: ${hydra.job.num}
  job:
    chdir: false
