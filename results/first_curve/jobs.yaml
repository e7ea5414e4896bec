0:
  config:
    duration: 10800.0
    seed: 0
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 250.0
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
      n_motor: 8
      synapses_per_pair: 10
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
        enabled: true
        noise_rate_hz: 35.0
        w_noise: 750.0
        w_inhibit_mean: -500.0
        w_inhibit_std: 50.0
        w_motor: 10.0
      _schema_: feedforward
    policy:
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    encoder:
      _schema_: pixel_axis
    sensor: &id002
      model: log
      contrast_threshold: 0.2
      log_eps: 1.0
      intensity_threshold: 10
      noise:
        threshold_sigma: 0.0
        shot_rate_hz: 0.0
        leak_rate_hz: 0.0
        refractory_s: 0.0
        cutoff_hz: 0.0
      record: false
      _schema_: dvs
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
      c_g: 1.0e-06
      mu: 0.0
      cp: 0.0
      simulate_retracted: false
      delete_retracted: false
      anneal: false
      anneal_lambda: 8.5e-05
      anneal_interval: 600.0
      baseline_tau: 0.0
      _schema_: spore
    task: &id004
      arena_m: 20.0
      wall_height_m: 4.0
      ball_radius_m: 2.0
      goal_radius_m: 2.0
      reach: overlap
      reset_min_distance_m: 6.0
      max_speed_mps: 6.0
      resolution: 16
      physics_dt: 0.01
      beta_lim_deg: 45.0
      v_lim_mps: 0.1
      renderer: analytic
      _schema_: reaching
  choices: &id005
    task: reaching
    policy: learn
    synapse: spore_reaching
    network: feedforward
    decoder: circular
    encoder: pixel_axis
    sensor: dvs
    hydra/env: default
    hydra/callbacks: null
    hydra/job_logging: default
    hydra/hydra_logging: default
    hydra/hydra_help: default
    hydra/help: default
    hydra/sweeper: basic
    hydra/launcher: joblib
    hydra/output: default
  timing:
    build_s: 40.00716683000064
    run_s: 609.807610351003
    rtf: 17.71050379935987
1:
  config:
    duration: 10800.0
    seed: 1
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 250.0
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
    policy:
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    encoder:
      _schema_: pixel_axis
    sensor: *id002
    synapse: *id003
    task: *id004
  choices: *id005
  timing:
    build_s: 2.677557672999683
    run_s: 593.047839122999
    rtf: 18.211009782905666
2:
  config:
    duration: 10800.0
    seed: 0
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 250.0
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
    policy:
      _schema_: random
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    encoder:
      _schema_: pixel_axis
    sensor: *id002
    synapse: *id003
    task: *id004
  choices: &id006
    task: reaching
    policy: random
    synapse: spore_reaching
    network: feedforward
    decoder: circular
    encoder: pixel_axis
    sensor: dvs
    hydra/env: default
    hydra/callbacks: null
    hydra/job_logging: default
    hydra/hydra_logging: default
    hydra/hydra_help: default
    hydra/help: default
    hydra/sweeper: basic
    hydra/launcher: joblib
    hydra/output: default
  timing:
    build_s: 1.9383198360010283
    run_s: 444.05053109399887
    rtf: 24.321556317908787
3:
  config:
    duration: 10800.0
    seed: 1
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 250.0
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
    policy:
      _schema_: random
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    encoder:
      _schema_: pixel_axis
    sensor: *id002
    synapse: *id003
    task: *id004
  choices: *id006
  timing:
    build_s: 2.0311811009960365
    run_s: 422.5458332199996
    rtf: 25.559357473008024
