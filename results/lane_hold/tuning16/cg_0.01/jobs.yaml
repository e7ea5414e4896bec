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
      c_g: 0.01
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
    build_s: 0.6571418980020098
    run_s: 104.87078066399408
    rtf: 171.63980172582094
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
    build_s: 0.5990185119953821
    run_s: 107.8329160439971
    rtf: 166.92491180203072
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
    build_s: 0.4166633149943664
    run_s: 94.22599848199752
    rtf: 191.0300797018247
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
    build_s: 0.39413687500200467
    run_s: 95.21358495800087
    rtf: 189.04865317212747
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
    build_s: 0.3350597460012068
    run_s: 108.78700708999531
    rtf: 165.46093583684393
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
    build_s: 0.3314114230015548
    run_s: 115.5464403740043
    rtf: 155.78151903024482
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
    build_s: 0.5371538629988208
    run_s: 116.38593907999893
    rtf: 154.6578576612037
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
    build_s: 0.4603767020016676
    run_s: 126.53318641599617
    rtf: 142.255170440602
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
    build_s: 0.5783340359994327
    run_s: 128.2933066839978
    rtf: 140.30350035591658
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
    build_s: 0.47426444700249704
    run_s: 137.10203336899576
    rtf: 131.28908126077815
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
    build_s: 0.5743886260024738
    run_s: 123.41932814100437
    rtf: 145.8442552809502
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
    build_s: 0.4947234259961988
    run_s: 127.3886372870038
    rtf: 141.29988657816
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
    build_s: 0.6192543389988714
    run_s: 114.9301017559992
    rtf: 156.61693259625451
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
    build_s: 0.5817331529979128
    run_s: 109.72223439299705
    rtf: 164.05061471432117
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
    build_s: 0.46012253299704753
    run_s: 124.90061107099609
    rtf: 144.11458715577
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
    build_s: 0.45055115000286605
    run_s: 126.56272592700407
    rtf: 142.22196834146592
