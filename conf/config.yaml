# spore-kit: a run composes a task with its sensor, encoder, decoder, network and synapse
# rule. Override any key on the command line (spore-kit synapse.cp=0 duration=3600);
# sweep with -m (spore-kit -m synapse.cp=0,0.25,1 seed=0,1,2).
defaults:
  - root_schema
  - sensor: dvs
  - encoder: pixel_axis
  - decoder: circular
  - network: feedforward
  - synapse: spore
  - task: reaching        # selects the paper's settings of the groups above for this task
  - _self_

duration: 500.0       # simulated seconds (the default job: about a minute of wall time)
device: runtime       # runtime (Cython in process) or standalone (a C++ binary, faster)
seed: 0               # seeds every random number: Brian2, numpy, network init, the task
dt: 1.0               # network time step, ms (the paper's NEST resolution)
control_dt: 10.0      # ms per control step: frames, actions and reward at 100 Hz
reward_tau: 1.0       # s, exponential smoothing of the reward delivered to the synapses
metrics_bin: 250.0    # s per metrics bin (the paper counts reaches per 250 s)
snapshot_every: 250.0 # s between synapse snapshots
progress: true

hydra:
  run:
    dir: outputs/${now:%Y-%m-%d}/${now:%H-%M-%S}
  sweep:
    dir: multirun/${now:%Y-%m-%d}/${now:%H-%M-%S}
    subdir: ${hydra.job.num}
  job:
    chdir: false
