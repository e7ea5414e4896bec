0:
  config:
    duration: 3600.0
    seed: 0
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: true
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    network: &id001
      n_motor: 8
      synapses_per_pair: 10
      theta_init_mean: 0.8
      theta_init_std: 0.6
      theta_init_min: 0.0
      motor: &id006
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
      _schema_: random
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
      cp: 0.25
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
    experiment: kaiser2019/random_policy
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
1:
  config:
    duration: 3600.0
    seed: 1
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: true
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    network: *id001
    policy:
      _schema_: random
    encoder:
      _schema_: pixel_axis
    sensor: *id002
    synapse: *id003
    task: *id004
  choices: *id005
2:
  config:
    duration: 3600.0
    seed: 2
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: true
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    network: *id001
    policy:
      _schema_: random
    encoder:
      _schema_: pixel_axis
    sensor: *id002
    synapse: *id003
    task: *id004
  choices: *id005
3:
  config:
    duration: 3600.0
    seed: 3
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: true
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    network: *id001
    policy:
      _schema_: random
    encoder:
      _schema_: pixel_axis
    sensor: *id002
    synapse: *id003
    task: *id004
  choices: *id005
4:
  config:
    duration: 3600.0
    seed: 4
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: true
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    network: *id001
    policy:
      _schema_: random
    encoder:
      _schema_: pixel_axis
    sensor: *id002
    synapse: *id003
    task: *id004
  choices: *id005
5:
  config:
    duration: 3600.0
    seed: 5
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: true
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    network: *id001
    policy:
      _schema_: random
    encoder:
      _schema_: pixel_axis
    sensor: *id002
    synapse: *id003
    task: *id004
  choices: *id005
6:
  config:
    duration: 3600.0
    seed: 6
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: true
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    network: *id001
    policy:
      _schema_: random
    encoder:
      _schema_: pixel_axis
    sensor: *id002
    synapse: *id003
    task: *id004
  choices: *id005
7:
  config:
    duration: 3600.0
    seed: 7
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: true
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    network: *id001
    policy:
      _schema_: random
    encoder:
      _schema_: pixel_axis
    sensor: *id002
    synapse: *id003
    task: *id004
  choices: *id005
8:
  config:
    duration: 3600.0
    seed: 8
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: true
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    network: *id001
    policy:
      _schema_: random
    encoder:
      _schema_: pixel_axis
    sensor: *id002
    synapse: *id003
    task: *id004
  choices: *id005
9:
  config:
    duration: 3600.0
    seed: 9
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: true
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    network: *id001
    policy:
      _schema_: random
    encoder:
      _schema_: pixel_axis
    sensor: *id002
    synapse: *id003
    task: *id004
  choices: *id005
10:
  config:
    duration: 3600.0
    seed: 10
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: true
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    network: *id001
    policy:
      _schema_: random
    encoder:
      _schema_: pixel_axis
    sensor: *id002
    synapse: *id003
    task: *id004
  choices: *id005
11:
  config:
    duration: 3600.0
    seed: 11
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: true
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    network: *id001
    policy:
      _schema_: random
    encoder:
      _schema_: pixel_axis
    sensor: *id002
    synapse: *id003
    task: *id004
  choices: *id005
12:
  config:
    duration: 3600.0
    seed: 0
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: true
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: &id007
      tau_ms: 100.0
      mode: difference
      boundaries:
      - -10.0
      - -2.5
      - 2.5
      - 10.0
      ratio_boundaries:
      - -0.5
      - -0.1
      - 0.1
      - 0.5
      commands_deg:
      - -30.0
      - -15.0
      - 0.0
      - 15.0
      - 30.0
      _schema_: steering
    network: &id008
      n_motor: 8
      synapses_per_pair: 1
      theta_init_mean: 0.8
      theta_init_std: 0.6
      theta_init_min: 0.0
      motor: *id006
      exploration:
        enabled: false
        noise_rate_hz: 35.0
        w_noise: 750.0
        w_inhibit_mean: -500.0
        w_inhibit_std: 50.0
        w_motor: 10.0
      _schema_: feedforward
    policy:
      _schema_: random
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: &id009
      beta: 1.0e-07
      tau_e: 2000.0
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
      cp: 0.25
      simulate_retracted: false
      delete_retracted: false
      anneal: true
      anneal_lambda: 8.5e-05
      anneal_interval: 600.0
      baseline_tau: 0.0
      _schema_: spore
    task: &id010
      track:
        segments:
        - - straight
          - 6.0
        - - arc
          - 3.0
          - 180.0
        - - straight
          - 2.0
        - - arc
          - 3.0
          - 30.0
        - - arc
          - 3.0
          - -30.0
        - - straight
          - 1.0
        - - arc
          - 2.598076211353316
          - 180.0
        lane_width_m: 0.5
        line_width_m: 0.04
        dash_m: 0.3
        texel_m: 0.015
        margin_m: 3.0
      vehicle: bicycle
      speed_mps: 0.5
      wheelbase_m: 0.325
      physics_dt: 0.002
      width: 128
      height: 32
      camera_height_m: 0.3
      camera_forward_m: 0.1
      camera_pitch_deg: 20.0
      camera_fov_deg: 22.0
      renderer: homography
      reset_on: right_lane
      start_s: 6.0
      _schema_: lane_following
  choices: &id011
    experiment: kaiser2019/random_policy
    task: lane_following
    policy: random
    synapse: spore_lane_following
    network: feedforward
    decoder: steering
    encoder: pooled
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
13:
  config:
    duration: 3600.0
    seed: 1
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: true
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id007
    network: *id008
    policy:
      _schema_: random
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id009
    task: *id010
  choices: *id011
14:
  config:
    duration: 3600.0
    seed: 2
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: true
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id007
    network: *id008
    policy:
      _schema_: random
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id009
    task: *id010
  choices: *id011
15:
  config:
    duration: 3600.0
    seed: 3
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: true
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id007
    network: *id008
    policy:
      _schema_: random
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id009
    task: *id010
  choices: *id011
16:
  config:
    duration: 3600.0
    seed: 4
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: true
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id007
    network: *id008
    policy:
      _schema_: random
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id009
    task: *id010
  choices: *id011
17:
  config:
    duration: 3600.0
    seed: 5
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: true
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id007
    network: *id008
    policy:
      _schema_: random
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id009
    task: *id010
  choices: *id011
18:
  config:
    duration: 3600.0
    seed: 6
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: true
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id007
    network: *id008
    policy:
      _schema_: random
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id009
    task: *id010
  choices: *id011
19:
  config:
    duration: 3600.0
    seed: 7
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: true
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id007
    network: *id008
    policy:
      _schema_: random
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id009
    task: *id010
  choices: *id011
20:
  config:
    duration: 3600.0
    seed: 8
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: true
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id007
    network: *id008
    policy:
      _schema_: random
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id009
    task: *id010
  choices: *id011
21:
  config:
    duration: 3600.0
    seed: 9
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: true
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id007
    network: *id008
    policy:
      _schema_: random
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id009
    task: *id010
  choices: *id011
22:
  config:
    duration: 3600.0
    seed: 10
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: true
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id007
    network: *id008
    policy:
      _schema_: random
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id009
    task: *id010
  choices: *id011
23:
  config:
    duration: 3600.0
    seed: 11
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: true
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id007
    network: *id008
    policy:
      _schema_: random
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id009
    task: *id010
  choices: *id011
