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
      count_weight_changes: false
      _schema_: feedforward
    policy:
      _schema_: random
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
  timing:
    build_s: 36.36509566499444
    run_s: 155.10938604800322
    rtf: 23.20942717732035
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
  choices: *id005
  timing:
    build_s: 1.7465455339988694
    run_s: 136.9735052210017
    rtf: 26.28245509371709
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
  choices: *id005
  timing:
    build_s: 1.4788236460008193
    run_s: 132.27423238600022
    rtf: 27.21618515611224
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
  choices: *id005
  timing:
    build_s: 1.629616852995241
    run_s: 130.3133589920035
    rtf: 27.62571717778305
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
  choices: *id005
  timing:
    build_s: 1.2808227039931808
    run_s: 126.77546525999787
    rtf: 28.396661709084864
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
  choices: *id005
  timing:
    build_s: 1.421309306009789
    run_s: 153.0650295529922
    rtf: 23.51941531330417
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
  choices: *id005
  timing:
    build_s: 1.4568285760033177
    run_s: 125.60924735899607
    rtf: 28.660310253361054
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
  choices: *id005
  timing:
    build_s: 1.69764172800933
    run_s: 119.07138761199894
    rtf: 30.23396360955169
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
  choices: *id005
  timing:
    build_s: 1.4497544659971027
    run_s: 151.84834327999852
    rtf: 23.707864848823757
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
  choices: *id005
  timing:
    build_s: 1.4116858939960366
    run_s: 133.50318683199293
    rtf: 26.96564842703283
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
  choices: *id005
  timing:
    build_s: 1.707602833994315
    run_s: 139.851229848995
    rtf: 25.741639911834287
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
  choices: *id005
  timing:
    build_s: 2.459765253996011
    run_s: 148.43736064499535
    rtf: 24.252654347646377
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
    network: &id007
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
      count_weight_changes: false
      _schema_: feedforward
    policy:
      _schema_: random
    decoder: &id008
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
      start: fixed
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
  timing:
    build_s: 15.281102984008612
    run_s: 125.74923991500691
    rtf: 28.628403658210708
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
    network: *id007
    policy:
      _schema_: random
    decoder: *id008
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id009
    task: *id010
  choices: *id011
  timing:
    build_s: 1.339915924007073
    run_s: 128.58109653099382
    rtf: 27.99789469155941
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
    network: *id007
    policy:
      _schema_: random
    decoder: *id008
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id009
    task: *id010
  choices: *id011
  timing:
    build_s: 1.342089911995572
    run_s: 130.19183796600555
    rtf: 27.65150301465133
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
    network: *id007
    policy:
      _schema_: random
    decoder: *id008
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id009
    task: *id010
  choices: *id011
  timing:
    build_s: 1.1448415420018137
    run_s: 129.32085280001047
    rtf: 27.83773785939423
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
    network: *id007
    policy:
      _schema_: random
    decoder: *id008
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id009
    task: *id010
  choices: *id011
  timing:
    build_s: 1.6390218950109556
    run_s: 149.1070143419929
    rtf: 24.143733384286097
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
    network: *id007
    policy:
      _schema_: random
    decoder: *id008
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id009
    task: *id010
  choices: *id011
  timing:
    build_s: 1.260503758006962
    run_s: 100.76778819799074
    rtf: 35.7257022742887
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
    network: *id007
    policy:
      _schema_: random
    decoder: *id008
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id009
    task: *id010
  choices: *id011
  timing:
    build_s: 1.0643255750037497
    run_s: 100.68871740200848
    rtf: 35.753757649198036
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
    network: *id007
    policy:
      _schema_: random
    decoder: *id008
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id009
    task: *id010
  choices: *id011
  timing:
    build_s: 0.9442303840041859
    run_s: 88.520743511006
    rtf: 40.668433829325025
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
    network: *id007
    policy:
      _schema_: random
    decoder: *id008
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id009
    task: *id010
  choices: *id011
  timing:
    build_s: 0.9132112060033251
    run_s: 95.83334122798988
    rtf: 37.56521429671863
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
    network: *id007
    policy:
      _schema_: random
    decoder: *id008
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id009
    task: *id010
  choices: *id011
  timing:
    build_s: 1.1978056450025178
    run_s: 104.65464581699052
    rtf: 34.39885512866115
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
    network: *id007
    policy:
      _schema_: random
    decoder: *id008
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id009
    task: *id010
  choices: *id011
  timing:
    build_s: 1.1769639390113298
    run_s: 87.28839437699935
    rtf: 41.242596174373055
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
    network: *id007
    policy:
      _schema_: random
    decoder: *id008
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id009
    task: *id010
  choices: *id011
  timing:
    build_s: 1.1962996900110738
    run_s: 85.80569097300759
    rtf: 41.9552591346473
