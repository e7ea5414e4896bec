# spore-kit: a run composes a task with its sensor, encoder, decoder, network and synapse
# rule. Override any key on the command line (spore-kit synapse.cp=0 duration=3600);
# sweep with -m (spore-kit -m synapse.cp=0,0.25,1 seed=0,1,2); in parallel with
# hydra/launcher=joblib, on a Slurm cluster with hydra/launcher=slurm (extra [sweep]).
defaults:
  - root_schema
  - _self_                # first: a task's config may set top-level keys (reward_tau, ...)
  - sensor: dvs
  - encoder: pixel_axis
  - decoder: circular
  - network: feedforward
  - synapse: spore
  - policy: learn         # or random / ideal (frozen reference policies) / file (a snapshot)
  - task: reaching        # selects the paper's settings of the groups above for this task

duration: 500.0       # simulated seconds (the default job: about a minute of wall time)
device: standalone    # standalone (the whole loop in compiled C++, fast) or runtime (Cython in process, for debugging)
seed: 0               # seeds every random number: Brian2, numpy, network init, the task
dt: 1.0               # network time step, ms (the paper's NEST resolution)
control_dt: 10.0      # ms per control step: frames, actions and reward at 100 Hz
reward_tau: 1.0       # s, exponential smoothing of the reward delivered to the synapses
reward_norm_tau: 0.0  # s, divide by the running mean over this time, as the SPORE examples (750); 0: off
metrics_bin: 250.0    # s per metrics bin (the paper counts reaches per 250 s)
snapshot_every: 250.0 # s between synapse snapshots
progress: true
video: false          # run.mp4: scene, camera, DVS events, motor activity, in the windows below
video_window: 30.0    # s filmed at the start and at the end (or set video_starts=[0,3600])

hydra:
  run:
    dir: outputs/${now:%Y-%m-%d}/${now:%H-%M-%S}
  sweep:
    dir: multirun/${now:%Y-%m-%d}/${now:%H-%M-%S}
    subdir: ${hydra.job.num}
  job:
    chdir: false
  callbacks:
    collect:    # joins the jobs' metrics into sweep.parquet when a multirun ends
      _target_: spore_kit.cli.callbacks.CollectSweep
