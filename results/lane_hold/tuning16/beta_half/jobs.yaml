0:
  config:
    duration: 18000.0
    seed: 100
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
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
      _schema_: learn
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
      beta: 5.0e-08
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
    experiment: kaiser2019/lane_annealing
    task: lane_following
    policy: learn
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
    build_s: 1.142673009999271
    run_s: 140.03040044999943
    rtf: 128.54351585195423
1:
  config:
    duration: 18000.0
    seed: 101
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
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
    build_s: 1.2039896049973322
    run_s: 144.6847215930029
    rtf: 124.408436508133
2:
  config:
    duration: 18000.0
    seed: 102
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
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
    build_s: 0.45122458399418974
    run_s: 132.2042435869953
    rtf: 136.1529668913792
3:
  config:
    duration: 18000.0
    seed: 103
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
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
    build_s: 0.4873780950001674
    run_s: 127.05169542899966
    rtf: 141.67461472451538
4:
  config:
    duration: 18000.0
    seed: 104
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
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
    build_s: 0.5526343989986344
    run_s: 112.3921048419943
    rtf: 160.1535982025177
5:
  config:
    duration: 18000.0
    seed: 105
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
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
    build_s: 0.47761574699688936
    run_s: 117.72676967900043
    rtf: 152.89640622162386
6:
  config:
    duration: 18000.0
    seed: 106
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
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
    build_s: 0.3817733749965555
    run_s: 124.95318973300164
    rtf: 144.0539456292566
7:
  config:
    duration: 18000.0
    seed: 107
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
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
    build_s: 0.4247228870008257
    run_s: 133.52199943400046
    rtf: 134.80924548989657
8:
  config:
    duration: 18000.0
    seed: 108
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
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
    build_s: 0.4643721840038779
    run_s: 126.67736155300372
    rtf: 142.09326575268562
9:
  config:
    duration: 18000.0
    seed: 109
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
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
    build_s: 0.6531990729999961
    run_s: 142.96531940999557
    rtf: 125.90466047489214
10:
  config:
    duration: 18000.0
    seed: 110
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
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
    build_s: 0.46540511599596357
    run_s: 131.0494608279987
    rtf: 137.35272076872445
11:
  config:
    duration: 18000.0
    seed: 111
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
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
    build_s: 0.4710806160001084
    run_s: 146.47117794599762
    rtf: 122.89107148872941
12:
  config:
    duration: 18000.0
    seed: 112
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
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
    build_s: 0.4923459889978403
    run_s: 132.2829337660005
    rtf: 136.07197457414102
13:
  config:
    duration: 18000.0
    seed: 113
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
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
    build_s: 0.6112210909996065
    run_s: 152.70685233400582
    rtf: 117.87290304844844
14:
  config:
    duration: 18000.0
    seed: 114
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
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
    build_s: 0.6191162030008854
    run_s: 154.97543881199817
    rtf: 116.1474368969907
15:
  config:
    duration: 18000.0
    seed: 115
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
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
    build_s: 0.6345675300035509
    run_s: 166.92425005599944
    rtf: 107.83334353134067
