0:
  config:
    duration: 1000.0
    seed: 7000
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
      count_weight_changes: false
      _schema_: feedforward
    policy:
      _schema_: random
    decoder: &id002
      tau_ms: 100.0
      mode: ratio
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
    encoder:
      window: 8
      _schema_: pooled
    sensor: &id003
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
    synapse: &id004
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
      max_param_change: 10.0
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
      baseline_tau: 25.0
      T_lambda: 0.0
      _schema_: spore
    task: &id005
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
      start: fixed
      start_s: 6.0
      reset_hold_s: 0.0
      _schema_: lane_following
  choices: &id006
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
  task: &id007
    performance: time_on_lane_s
    per_episode:
      time_on_lane_s: resets
      distance_on_lane_m: resets
    criterion:
    - 60.0
    - 0.0
  timing:
    build_s: 0.5544636850027018
    run_s: 4.85103553099907
    rtf: 206.14155340850496
1:
  config:
    duration: 1000.0
    seed: 7001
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
    decoder: *id002
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id004
    task: *id005
  choices: *id006
  task: *id007
  timing:
    build_s: 0.5542225339959259
    run_s: 4.9509131539962254
    rtf: 201.98294110508294
2:
  config:
    duration: 1000.0
    seed: 7002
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
    decoder: *id002
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id004
    task: *id005
  choices: *id006
  task: *id007
  timing:
    build_s: 0.35519647500041174
    run_s: 5.181680781999603
    rtf: 192.98757335146018
3:
  config:
    duration: 1000.0
    seed: 7003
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
    decoder: *id002
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id004
    task: *id005
  choices: *id006
  task: *id007
  timing:
    build_s: 0.3306299969990505
    run_s: 5.140533477002464
    rtf: 194.5323388075896
4:
  config:
    duration: 1000.0
    seed: 7004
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
    decoder: *id002
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id004
    task: *id005
  choices: *id006
  task: *id007
  timing:
    build_s: 0.30512395500409184
    run_s: 4.866734728995652
    rtf: 205.476578380587
5:
  config:
    duration: 1000.0
    seed: 7005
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
    decoder: *id002
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id004
    task: *id005
  choices: *id006
  task: *id007
  timing:
    build_s: 0.40724768999643857
    run_s: 5.554544619997614
    rtf: 180.03276027341187
6:
  config:
    duration: 1000.0
    seed: 7006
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
    decoder: *id002
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id004
    task: *id005
  choices: *id006
  task: *id007
  timing:
    build_s: 0.33775991600123234
    run_s: 5.587691212997015
    rtf: 178.96479277057972
7:
  config:
    duration: 1000.0
    seed: 7007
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
    decoder: *id002
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id004
    task: *id005
  choices: *id006
  task: *id007
  timing:
    build_s: 0.35625436500413343
    run_s: 5.222262438001053
    rtf: 191.48788707424174
8:
  config:
    duration: 1000.0
    seed: 7008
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
    decoder: *id002
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id004
    task: *id005
  choices: *id006
  task: *id007
  timing:
    build_s: 0.3298949099989841
    run_s: 5.323360032001801
    rtf: 187.85128076786478
9:
  config:
    duration: 1000.0
    seed: 7009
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
    decoder: *id002
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id004
    task: *id005
  choices: *id006
  task: *id007
  timing:
    build_s: 0.3823905469980673
    run_s: 5.048319840003387
    rtf: 198.08570607509864
10:
  config:
    duration: 1000.0
    seed: 7010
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
    decoder: *id002
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id004
    task: *id005
  choices: *id006
  task: *id007
  timing:
    build_s: 0.3715435999984038
    run_s: 5.76668416600296
    rtf: 173.40987840038517
11:
  config:
    duration: 1000.0
    seed: 7011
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
    decoder: *id002
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id004
    task: *id005
  choices: *id006
  task: *id007
  timing:
    build_s: 0.38444833700486924
    run_s: 5.619077709001431
    rtf: 177.96514869300688
