0:
  config:
    duration: 1000.0
    seed: 6000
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
    build_s: 0.7676170589984395
    run_s: 8.14396247699915
    rtf: 122.79034963929199
1:
  config:
    duration: 1000.0
    seed: 6001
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
    build_s: 1.020071923994692
    run_s: 6.881522171002871
    rtf: 145.31668650487921
2:
  config:
    duration: 1000.0
    seed: 6002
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
    build_s: 0.4306162819993915
    run_s: 6.93707978400198
    rtf: 144.15287572533916
3:
  config:
    duration: 1000.0
    seed: 6003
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
    build_s: 0.4701135019931826
    run_s: 6.988608052000927
    rtf: 143.0900105656501
4:
  config:
    duration: 1000.0
    seed: 6004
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
    build_s: 0.6022056779984268
    run_s: 10.461236563998682
    rtf: 95.59099384497257
5:
  config:
    duration: 1000.0
    seed: 6005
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
    build_s: 0.4086686200025724
    run_s: 6.6169054150013835
    rtf: 151.12804812546815
6:
  config:
    duration: 1000.0
    seed: 6006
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
    build_s: 0.4367149630052154
    run_s: 6.611759679995885
    rtf: 151.24566656975387
7:
  config:
    duration: 1000.0
    seed: 6007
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
    build_s: 0.4200094240004546
    run_s: 6.5897422449997975
    rtf: 151.75100372989334
8:
  config:
    duration: 1000.0
    seed: 6008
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
    build_s: 0.4509803609980736
    run_s: 7.044265386997722
    rtf: 141.95944432272472
9:
  config:
    duration: 1000.0
    seed: 6009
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
    build_s: 0.43722481399890967
    run_s: 9.02439329399931
    rtf: 110.81077335857482
10:
  config:
    duration: 1000.0
    seed: 6010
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
    build_s: 0.555359325997415
    run_s: 8.701977737000561
    rtf: 114.91640523832054
11:
  config:
    duration: 1000.0
    seed: 6011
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
    build_s: 0.4408806089995778
    run_s: 6.509494915000687
    rtf: 153.62174992956338
