0:
  config:
    duration: 3600.0
    seed: 0
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    network: &id001
      n_motor: 20
      synapses_per_pair: 1
      theta_init_mean: 0.8
      theta_init_std: 0.6
      theta_init_min: 0.0
      motor:
        tau_rise_exc: 2.0
        tau_fall_exc: 20.0
        tau_rise_inh: 1.0
        tau_fall_inh: 10.0
        dead_time: 1.0
        with_reset: true
        I_e: 0.0
        input_conductance: 1.0
        c_1: 0.0
        c_2: 1.238
        c_3: 0.25
        target_rate: 10.0
        target_adaptation_speed: 0.0
      exploration:
        enabled: false
        noise_rate_hz: 35.0
        w_noise: 750.0
        w_inhibit_mean: -500.0
        w_inhibit_std: 50.0
        w_motor: 10.0
      _schema_: feedforward
    decoder:
      n_dims: 1
      tau_ms: 50.0
      scale_hz: 20.0
      _schema_: box
    policy:
      _schema_: learn
    encoder: &id002
      fields: 10
      low:
      - -1.0
      - -1.0
      - -8.0
      high:
      - 1.0
      - 1.0
      - 8.0
      width: 1.0
      max_rate_hz: 100.0
      _schema_: population
    sensor:
      _schema_: observation
    synapse: &id003
      beta: 1.0e-07
      tau_e: 1000.0
      tau_g: 50000.0
      tau_r: 2.0
      tau_m: 20.0
      psp_cutoff: 0.0001
      T: 0.1
      T_g: 0.0
      theta_min: -2.0
      theta_max: 5.0
      max_param_change: 40.0
      c_e: 0.0
      theta0: 3.0
      w0: 1.0
      T_u: 100.0
      c_g: 1.0
      mu: 0.0
      cp: 1.0
      simulate_retracted: false
      delete_retracted: false
      anneal: false
      anneal_lambda: 8.5e-05
      anneal_interval: 600.0
      baseline_tau: 10.0
      _schema_: spore
    task: &id004
      env_id: Pendulum-v1
      kwargs: {}
      observe: vector
      env_steps: 1
      terminal_reward: 0.0
      height: 32
      width: 48
      _schema_: gym
  choices: &id005
    experiment: gym/pendulum
    task: gym
    policy: learn
    synapse: spore_gym
    network: feedforward
    decoder: box
    encoder: population
    sensor: observation
    hydra/env: default
    hydra/callbacks: null
    hydra/job_logging: default
    hydra/hydra_logging: default
    hydra/hydra_help: default
    hydra/help: default
    hydra/sweeper: basic
    hydra/launcher: joblib
    hydra/output: default
1:
  config:
    duration: 3600.0
    seed: 1
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    network: *id001
    decoder:
      n_dims: 1
      tau_ms: 50.0
      scale_hz: 20.0
      _schema_: box
    policy:
      _schema_: learn
    encoder: *id002
    sensor:
      _schema_: observation
    synapse: *id003
    task: *id004
  choices: *id005
2:
  config:
    duration: 3600.0
    seed: 2
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    network: *id001
    decoder:
      n_dims: 1
      tau_ms: 50.0
      scale_hz: 20.0
      _schema_: box
    policy:
      _schema_: learn
    encoder: *id002
    sensor:
      _schema_: observation
    synapse: *id003
    task: *id004
  choices: *id005
3:
  config:
    duration: 3600.0
    seed: 3
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    network: *id001
    decoder:
      n_dims: 1
      tau_ms: 50.0
      scale_hz: 20.0
      _schema_: box
    policy:
      _schema_: learn
    encoder: *id002
    sensor:
      _schema_: observation
    synapse: *id003
    task: *id004
  choices: *id005
4:
  config:
    duration: 3600.0
    seed: 4
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    network: *id001
    decoder:
      n_dims: 1
      tau_ms: 50.0
      scale_hz: 20.0
      _schema_: box
    policy:
      _schema_: learn
    encoder: *id002
    sensor:
      _schema_: observation
    synapse: *id003
    task: *id004
  choices: *id005
5:
  config:
    duration: 3600.0
    seed: 5
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    network: *id001
    decoder:
      n_dims: 1
      tau_ms: 50.0
      scale_hz: 20.0
      _schema_: box
    policy:
      _schema_: learn
    encoder: *id002
    sensor:
      _schema_: observation
    synapse: *id003
    task: *id004
  choices: *id005
6:
  config:
    duration: 3600.0
    seed: 6
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    network: *id001
    decoder:
      n_dims: 1
      tau_ms: 50.0
      scale_hz: 20.0
      _schema_: box
    policy:
      _schema_: learn
    encoder: *id002
    sensor:
      _schema_: observation
    synapse: *id003
    task: *id004
  choices: *id005
7:
  config:
    duration: 3600.0
    seed: 7
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    network: *id001
    decoder:
      n_dims: 1
      tau_ms: 50.0
      scale_hz: 20.0
      _schema_: box
    policy:
      _schema_: learn
    encoder: *id002
    sensor:
      _schema_: observation
    synapse: *id003
    task: *id004
  choices: *id005
8:
  config:
    duration: 3600.0
    seed: 0
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    network: *id001
    decoder:
      n_dims: 1
      tau_ms: 50.0
      scale_hz: 20.0
      _schema_: box
    policy:
      _schema_: random
    encoder: *id002
    sensor:
      _schema_: observation
    synapse: *id003
    task: *id004
  choices: &id006
    experiment: gym/pendulum
    task: gym
    policy: random
    synapse: spore_gym
    network: feedforward
    decoder: box
    encoder: population
    sensor: observation
    hydra/env: default
    hydra/callbacks: null
    hydra/job_logging: default
    hydra/hydra_logging: default
    hydra/hydra_help: default
    hydra/help: default
    hydra/sweeper: basic
    hydra/launcher: joblib
    hydra/output: default
9:
  config:
    duration: 3600.0
    seed: 1
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    network: *id001
    decoder:
      n_dims: 1
      tau_ms: 50.0
      scale_hz: 20.0
      _schema_: box
    policy:
      _schema_: random
    encoder: *id002
    sensor:
      _schema_: observation
    synapse: *id003
    task: *id004
  choices: *id006
10:
  config:
    duration: 3600.0
    seed: 2
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    network: *id001
    decoder:
      n_dims: 1
      tau_ms: 50.0
      scale_hz: 20.0
      _schema_: box
    policy:
      _schema_: random
    encoder: *id002
    sensor:
      _schema_: observation
    synapse: *id003
    task: *id004
  choices: *id006
11:
  config:
    duration: 3600.0
    seed: 3
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    network: *id001
    decoder:
      n_dims: 1
      tau_ms: 50.0
      scale_hz: 20.0
      _schema_: box
    policy:
      _schema_: random
    encoder: *id002
    sensor:
      _schema_: observation
    synapse: *id003
    task: *id004
  choices: *id006
12:
  config:
    duration: 3600.0
    seed: 4
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    network: *id001
    decoder:
      n_dims: 1
      tau_ms: 50.0
      scale_hz: 20.0
      _schema_: box
    policy:
      _schema_: random
    encoder: *id002
    sensor:
      _schema_: observation
    synapse: *id003
    task: *id004
  choices: *id006
13:
  config:
    duration: 3600.0
    seed: 5
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    network: *id001
    decoder:
      n_dims: 1
      tau_ms: 50.0
      scale_hz: 20.0
      _schema_: box
    policy:
      _schema_: random
    encoder: *id002
    sensor:
      _schema_: observation
    synapse: *id003
    task: *id004
  choices: *id006
14:
  config:
    duration: 3600.0
    seed: 6
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    network: *id001
    decoder:
      n_dims: 1
      tau_ms: 50.0
      scale_hz: 20.0
      _schema_: box
    policy:
      _schema_: random
    encoder: *id002
    sensor:
      _schema_: observation
    synapse: *id003
    task: *id004
  choices: *id006
15:
  config:
    duration: 3600.0
    seed: 7
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    network: *id001
    decoder:
      n_dims: 1
      tau_ms: 50.0
      scale_hz: 20.0
      _schema_: box
    policy:
      _schema_: random
    encoder: *id002
    sensor:
      _schema_: observation
    synapse: *id003
    task: *id004
  choices: *id006
