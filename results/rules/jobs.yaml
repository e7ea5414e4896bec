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
      motor: &id020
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
      count_weight_changes: true
      _schema_: feedforward
    policy:
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: &id002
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
      T_lambda: 0.0
      _schema_: spore
    encoder:
      _schema_: pixel_axis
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
    experiment: rules/leaderboard
    rule: spore
    task: reaching
    policy: learn
    network: feedforward
    decoder: circular
    encoder: pixel_axis
    sensor: dvs
    synapse: bench/reaching/spore
    hydra/env: default
    hydra/callbacks: null
    hydra/job_logging: default
    hydra/hydra_logging: default
    hydra/hydra_help: default
    hydra/help: default
    hydra/sweeper: basic
    hydra/launcher: joblib
    hydra/output: default
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.87937475599756
    run_s: 26.066450220998377
    rtf: 138.10856367009055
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id002
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id005
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.8344421149959089
    run_s: 27.544500487012556
    rtf: 130.69759612077291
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id002
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id005
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.4393254679889651
    run_s: 25.358081685000798
    rtf: 141.96657478745269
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id002
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id005
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.4533384690003004
    run_s: 26.600095614005113
    rtf: 135.33785939117368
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id002
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id005
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.4789431480021449
    run_s: 27.588685037000687
    rtf: 130.48827789986527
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id002
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id005
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.5727811679971637
    run_s: 29.549087077000877
    rtf: 121.83117504168209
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id002
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id005
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.56538515300781
    run_s: 27.539085110998712
    rtf: 130.723296924712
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id002
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id005
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.5027131489914609
    run_s: 28.096592295987648
    rtf: 128.12941733557133
8:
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
    network: *id001
    policy:
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: &id006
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
      baseline_tau: 25.0
      T_lambda: 0.0
      _schema_: spore
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: &id007
    experiment: rules/leaderboard
    rule: spore_baseline
    task: reaching
    policy: learn
    network: feedforward
    decoder: circular
    encoder: pixel_axis
    sensor: dvs
    synapse: bench/reaching/spore_baseline
    hydra/env: default
    hydra/callbacks: null
    hydra/job_logging: default
    hydra/hydra_logging: default
    hydra/hydra_help: default
    hydra/help: default
    hydra/sweeper: basic
    hydra/launcher: joblib
    hydra/output: default
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.5306929469952593
    run_s: 30.209302862000186
    rtf: 119.16858910797256
9:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id006
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id007
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.6052476270124316
    run_s: 28.931725083006313
    rtf: 124.4308795853497
10:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id006
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id007
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.5549370310036466
    run_s: 31.89597922899702
    rtf: 112.86689065583528
11:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id006
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id007
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.5988538259989582
    run_s: 32.31821580999531
    rtf: 111.39228790243426
12:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id006
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id007
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.5285408409981756
    run_s: 30.109855396003695
    rtf: 119.56218163963042
13:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id006
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id007
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.5008418359939242
    run_s: 31.150564014998963
    rtf: 115.56773091705831
14:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id006
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id007
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.5212018199963495
    run_s: 29.324832486003288
    rtf: 122.76284959916741
15:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id006
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id007
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.6810641799966106
    run_s: 33.95196897200367
    rtf: 106.03214214081402
16:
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
    network: *id001
    policy:
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: &id008
      Wmin: 0.0
      Wmax: 7.39
      theta0: 3.0
      w0: 1.0
      A_plus: 1.0
      A_minus: 1.5
      tau_plus: 20.0
      tau_minus: 20.0
      tau_c: 1000.0
      tau_n: 200.0
      b: 0.0
      lr: 1.0e-09
      _schema_: rstdp
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: &id009
    experiment: rules/leaderboard
    rule: rstdp
    task: reaching
    policy: learn
    network: feedforward
    decoder: circular
    encoder: pixel_axis
    sensor: dvs
    synapse: bench/reaching/rstdp
    hydra/env: default
    hydra/callbacks: null
    hydra/job_logging: default
    hydra/hydra_logging: default
    hydra/hydra_help: default
    hydra/help: default
    hydra/sweeper: basic
    hydra/launcher: joblib
    hydra/output: default
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.7454525299981469
    run_s: 61.36372967599891
    rtf: 58.66657745557571
17:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id008
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id009
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.49701817700406536
    run_s: 56.247891506005544
    rtf: 64.00239908753967
18:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id008
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id009
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.5579857800039463
    run_s: 59.21750752699154
    rtf: 60.79283222717721
19:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id008
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id009
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.4821864569967147
    run_s: 61.93834659999993
    rtf: 58.12231352007068
20:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id008
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id009
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.4249223850056296
    run_s: 56.226289604994236
    rtf: 64.0269885366975
21:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id008
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id009
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.6109217750054086
    run_s: 59.14583622998907
    rtf: 60.86649930861355
22:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id008
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id009
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.49309275300765876
    run_s: 67.99201317000552
    rtf: 52.94739532125119
23:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id008
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id009
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.49830688298970927
    run_s: 64.25871347700013
    rtf: 56.0235305876227
24:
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
    network: *id001
    policy:
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: &id010
      Wmin: 0.0
      Wmax: 7.39
      theta0: 3.0
      w0: 1.0
      gamma: 0.001
      A_plus: 1.0
      A_minus: -1.0
      tau_plus: 20.0
      tau_minus: 20.0
      _schema_: mstdp
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: &id011
    experiment: rules/leaderboard
    rule: mstdp
    task: reaching
    policy: learn
    network: feedforward
    decoder: circular
    encoder: pixel_axis
    sensor: dvs
    synapse: bench/reaching/mstdp
    hydra/env: default
    hydra/callbacks: null
    hydra/job_logging: default
    hydra/hydra_logging: default
    hydra/hydra_help: default
    hydra/help: default
    hydra/sweeper: basic
    hydra/launcher: joblib
    hydra/output: default
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.4962366440013284
    run_s: 46.51539764799236
    rtf: 77.39372728237612
25:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id010
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id011
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.5119982150063151
    run_s: 46.53685911600769
    rtf: 77.35803550957044
26:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id010
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id011
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.49524473400379065
    run_s: 39.176560166000854
    rtf: 91.89168177976582
27:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id010
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id011
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.6313260030001402
    run_s: 37.349012462000246
    rtf: 96.38809068011433
28:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id010
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id011
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.41992996499175206
    run_s: 37.269065524000325
    rtf: 96.59485552922415
29:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id010
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id011
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.41778545499255415
    run_s: 37.65990244600107
    rtf: 95.59238782314657
30:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id010
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id011
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.45424401099444367
    run_s: 38.767991182990954
    rtf: 92.8601119157152
31:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id010
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id011
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.4140480179921724
    run_s: 39.711880446993746
    rtf: 90.65297234678107
32:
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
    network: *id001
    policy:
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: &id012
      Wmin: 0.0
      Wmax: 7.39
      theta0: 3.0
      w0: 1.0
      gamma: 0.001
      A_plus: 1.0
      A_minus: -1.0
      tau_plus: 20.0
      tau_minus: 20.0
      tau_z: 25.0
      _schema_: mstdpet
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: &id013
    experiment: rules/leaderboard
    rule: mstdpet
    task: reaching
    policy: learn
    network: feedforward
    decoder: circular
    encoder: pixel_axis
    sensor: dvs
    synapse: bench/reaching/mstdpet
    hydra/env: default
    hydra/callbacks: null
    hydra/job_logging: default
    hydra/hydra_logging: default
    hydra/hydra_help: default
    hydra/help: default
    hydra/sweeper: basic
    hydra/launcher: joblib
    hydra/output: default
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.6160875929926988
    run_s: 47.61344062798889
    rtf: 75.60890270727023
33:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id012
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id013
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.44476864101307
    run_s: 46.678591097996105
    rtf: 77.12315036334819
34:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id012
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id013
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.4660823669983074
    run_s: 45.26785781599756
    rtf: 79.52662603636102
35:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id012
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id013
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.4286282149987528
    run_s: 47.91982645500684
    rtf: 75.12548075231726
36:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id012
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id013
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.43319520000659395
    run_s: 48.76388502000191
    rtf: 73.8251269053595
37:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id012
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id013
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.49971102000563405
    run_s: 47.61047060599958
    rtf: 75.61361931898968
38:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id012
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id013
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.44206341900280677
    run_s: 42.75848351500463
    rtf: 84.19381849070263
39:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id012
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id013
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.4060382449970348
    run_s: 44.28775664899149
    rtf: 81.28657381615147
40:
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
    network: *id001
    policy:
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: &id014
      Wmin: 0.0
      Wmax: 7.39
      theta0: 3.0
      w0: 1.0
      baseline_tau: 0.0
      tau_r: 2.0
      tau_m: 20.0
      psp_cutoff: 0.0001
      eta: 0.001
      tau_e: 1000.0
      _schema_: rmax
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: &id015
    experiment: rules/leaderboard
    rule: rmax
    task: reaching
    policy: learn
    network: feedforward
    decoder: circular
    encoder: pixel_axis
    sensor: dvs
    synapse: bench/reaching/rmax
    hydra/env: default
    hydra/callbacks: null
    hydra/job_logging: default
    hydra/hydra_logging: default
    hydra/hydra_help: default
    hydra/help: default
    hydra/sweeper: basic
    hydra/launcher: joblib
    hydra/output: default
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.4716929689893732
    run_s: 30.733553792000748
    rtf: 117.13581918850527
41:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id014
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id015
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.54313153399562
    run_s: 32.55303025500325
    rtf: 110.58878303492796
42:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id014
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id015
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.4418806909961859
    run_s: 32.417456138005946
    rtf: 111.05128004721477
43:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id014
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id015
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.44588916400971357
    run_s: 34.07597346899274
    rtf: 105.64628486038121
44:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id014
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id015
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.4788408759923186
    run_s: 35.194343833994935
    rtf: 102.28916376394227
45:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id014
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id015
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.4727822139975615
    run_s: 37.38179323000077
    rtf: 96.30356622674856
46:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id014
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id015
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.4499350200057961
    run_s: 36.778898493008455
    rtf: 97.88221364716368
47:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id014
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id015
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.5252975610055728
    run_s: 39.10401953100518
    rtf: 92.06214714437724
48:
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
    network: *id001
    policy:
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: &id016
      Wmin: 0.0
      Wmax: 7.39
      theta0: 3.0
      w0: 1.0
      baseline_tau: 5.0
      tau_r: 2.0
      tau_m: 20.0
      psp_cutoff: 0.0001
      eta: 1.0e-05
      tau_a: 20.0
      tau_abar: 1000.0
      tau_e: 0.0
      _schema_: eh
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: &id017
    experiment: rules/leaderboard
    rule: eh
    task: reaching
    policy: learn
    network: feedforward
    decoder: circular
    encoder: pixel_axis
    sensor: dvs
    synapse: bench/reaching/eh
    hydra/env: default
    hydra/callbacks: null
    hydra/job_logging: default
    hydra/hydra_logging: default
    hydra/hydra_help: default
    hydra/help: default
    hydra/sweeper: basic
    hydra/launcher: joblib
    hydra/output: default
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.6394285679998575
    run_s: 52.351529177001794
    rtf: 68.7658996135206
49:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id016
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id017
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.5332370949909091
    run_s: 49.88469108499703
    rtf: 72.16642865174946
50:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id016
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id017
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.6680249780038139
    run_s: 45.78557575200102
    rtf: 78.62738298846585
51:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id016
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id017
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.5028710350015899
    run_s: 48.12265590899915
    rtf: 74.80883862286545
52:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id016
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id017
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.5093391870032065
    run_s: 46.058391558006406
    rtf: 78.16165259410162
53:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id016
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id017
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.5773637430102099
    run_s: 48.63294577000488
    rtf: 74.0238935355702
54:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id016
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id017
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.46844391099875793
    run_s: 43.889408137998544
    rtf: 82.02434602628405
55:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id016
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id017
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.5715393760037841
    run_s: 48.28408020299685
    rtf: 74.55873623075787
56:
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
    network: *id001
    policy:
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse:
      theta0: 3.0
      w0: 1.0
      update_ms: 100.0
      _schema_: static
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: &id018
    experiment: rules/leaderboard
    rule: static
    task: reaching
    policy: learn
    network: feedforward
    decoder: circular
    encoder: pixel_axis
    sensor: dvs
    synapse: bench/reaching/static
    hydra/env: default
    hydra/callbacks: null
    hydra/job_logging: default
    hydra/hydra_logging: default
    hydra/hydra_help: default
    hydra/help: default
    hydra/sweeper: basic
    hydra/launcher: joblib
    hydra/output: default
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.6510775170027046
    run_s: 23.778463553011534
    rtf: 151.39750270130727
57:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse:
      theta0: 3.0
      w0: 1.0
      update_ms: 100.0
      _schema_: static
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id018
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.48766601500392426
    run_s: 27.24725760500587
    rtf: 132.12338842271626
58:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse:
      theta0: 3.0
      w0: 1.0
      update_ms: 100.0
      _schema_: static
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id018
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.44319034498766996
    run_s: 27.4723709430109
    rtf: 131.04074662750784
59:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse:
      theta0: 3.0
      w0: 1.0
      update_ms: 100.0
      _schema_: static
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id018
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.5085318219935289
    run_s: 28.74381572799757
    rtf: 125.24433200055144
60:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse:
      theta0: 3.0
      w0: 1.0
      update_ms: 100.0
      _schema_: static
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id018
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.6194752390001668
    run_s: 28.84698568598833
    rtf: 124.79640123191818
61:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse:
      theta0: 3.0
      w0: 1.0
      update_ms: 100.0
      _schema_: static
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id018
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.7261995090084383
    run_s: 30.35858023299079
    rtf: 118.58262054323166
62:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse:
      theta0: 3.0
      w0: 1.0
      update_ms: 100.0
      _schema_: static
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id018
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.5160883979988284
    run_s: 24.946198042001924
    rtf: 144.31056764396234
63:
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
      _schema_: learn
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse:
      theta0: 3.0
      w0: 1.0
      update_ms: 100.0
      _schema_: static
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id018
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.47468918000231497
    run_s: 25.004090597998584
    rtf: 143.9764420101788
64:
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
    network: *id001
    policy:
      _schema_: random
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    synapse: *id002
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: &id019
    experiment: rules/leaderboard
    rule: random
    task: reaching
    policy: random
    network: feedforward
    decoder: circular
    encoder: pixel_axis
    sensor: dvs
    synapse: bench/reaching/random
    hydra/env: default
    hydra/callbacks: null
    hydra/job_logging: default
    hydra/hydra_logging: default
    hydra/hydra_help: default
    hydra/help: default
    hydra/sweeper: basic
    hydra/launcher: joblib
    hydra/output: default
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.5594159840111388
    run_s: 28.213784924009815
    rtf: 127.59720149905924
65:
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
    synapse: *id002
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id019
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.5289508090063464
    run_s: 28.603050420002546
    rtf: 125.86070181809929
66:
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
    synapse: *id002
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id019
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.5511102999880677
    run_s: 29.112520131006022
    rtf: 123.6581369046733
67:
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
    synapse: *id002
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id019
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.5566647789964918
    run_s: 30.822280403997866
    rtf: 116.79862595543239
68:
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
    synapse: *id002
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id019
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.5846614729962312
    run_s: 31.712427491002018
    rtf: 113.52016495808945
69:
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
    synapse: *id002
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id019
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.6747679950058227
    run_s: 31.581818032995216
    rtf: 113.98963784285273
70:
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
    synapse: *id002
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id019
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.5650924550136551
    run_s: 30.462300806000712
    rtf: 118.17886058333593
71:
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
    synapse: *id002
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    task: *id004
  choices: *id019
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.6302762269915547
    run_s: 29.705098302001716
    rtf: 121.19131751055035
72:
  config:
    duration: 3600.0
    seed: 0
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: &id021
      n_motor: 20
      synapses_per_pair: 1
      theta_init_mean: 0.8
      theta_init_std: 0.6
      theta_init_min: 0.0
      motor: *id020
      exploration: &id041
        enabled: false
        noise_rate_hz: 35.0
        w_noise: 750.0
        w_inhibit_mean: -500.0
        w_inhibit_std: 50.0
        w_motor: 10.0
      count_weight_changes: true
      _schema_: feedforward
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: &id022
      fields: 10
      low:
      - -2.4
      - -2.0
      - -0.21
      - -2.0
      high:
      - 2.4
      - 2.0
      - 0.21
      - 2.0
      width: 1.0
      max_rate_hz: 100.0
      _schema_: population
    sensor:
      _schema_: observation
    synapse: &id023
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
      T_lambda: 0.0
      _schema_: spore
    task: &id024
      env_id: CartPole-v1
      kwargs: {}
      observe: vector
      env_steps: 1
      terminal_reward: -1.0
      height: 32
      width: 48
      _schema_: gym
  choices: &id025
    experiment: rules/leaderboard
    rule: spore
    task: gym
    policy: learn
    network: feedforward
    decoder: argmax
    encoder: population_cartpole
    sensor: observation
    synapse: bench/gym/spore
    hydra/env: default
    hydra/callbacks: null
    hydra/job_logging: default
    hydra/hydra_logging: default
    hydra/hydra_help: default
    hydra/help: default
    hydra/sweeper: basic
    hydra/launcher: joblib
    hydra/output: default
  task: &id026
    performance: episode_return
    per_episode:
      episode_return: episodes
      episode_length: episodes
    criterion: null
  timing:
    build_s: 0.7586441690000356
    run_s: 12.14028789200529
    rtf: 296.5333303480141
73:
  config:
    duration: 3600.0
    seed: 1
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id023
    task: *id024
  choices: *id025
  task: *id026
  timing:
    build_s: 2.569960701999662
    run_s: 11.980285457000718
    rtf: 300.49367462244635
74:
  config:
    duration: 3600.0
    seed: 2
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id023
    task: *id024
  choices: *id025
  task: *id026
  timing:
    build_s: 0.38418084799923236
    run_s: 15.453587089999928
    rtf: 232.95562247354033
75:
  config:
    duration: 3600.0
    seed: 3
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id023
    task: *id024
  choices: *id025
  task: *id026
  timing:
    build_s: 0.5253878560033627
    run_s: 13.235695160001342
    rtf: 271.9917583837459
76:
  config:
    duration: 3600.0
    seed: 4
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id023
    task: *id024
  choices: *id025
  task: *id026
  timing:
    build_s: 0.37217688600503607
    run_s: 11.470854768995196
    rtf: 313.838861401202
77:
  config:
    duration: 3600.0
    seed: 5
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id023
    task: *id024
  choices: *id025
  task: *id026
  timing:
    build_s: 0.40759994499967434
    run_s: 12.193397508999624
    rtf: 295.2417484415591
78:
  config:
    duration: 3600.0
    seed: 6
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id023
    task: *id024
  choices: *id025
  task: *id026
  timing:
    build_s: 0.5097979510028381
    run_s: 13.860948631998326
    rtf: 259.72248332912187
79:
  config:
    duration: 3600.0
    seed: 7
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id023
    task: *id024
  choices: *id025
  task: *id026
  timing:
    build_s: 0.428091043002496
    run_s: 12.280784905000473
    rtf: 293.14087233415813
80:
  config:
    duration: 3600.0
    seed: 0
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: &id027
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
      baseline_tau: 25.0
      T_lambda: 0.0
      _schema_: spore
    task: *id024
  choices: &id028
    experiment: rules/leaderboard
    rule: spore_baseline
    task: gym
    policy: learn
    network: feedforward
    decoder: argmax
    encoder: population_cartpole
    sensor: observation
    synapse: bench/gym/spore_baseline
    hydra/env: default
    hydra/callbacks: null
    hydra/job_logging: default
    hydra/hydra_logging: default
    hydra/hydra_help: default
    hydra/help: default
    hydra/sweeper: basic
    hydra/launcher: joblib
    hydra/output: default
  task: *id026
  timing:
    build_s: 1.6062787770060822
    run_s: 13.91351398799452
    rtf: 258.74124991762056
81:
  config:
    duration: 3600.0
    seed: 1
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id027
    task: *id024
  choices: *id028
  task: *id026
  timing:
    build_s: 1.9246534049962065
    run_s: 11.35382302099606
    rtf: 317.0738167525334
82:
  config:
    duration: 3600.0
    seed: 2
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id027
    task: *id024
  choices: *id028
  task: *id026
  timing:
    build_s: 0.4253686709998874
    run_s: 14.96283453200158
    rtf: 240.59612450438746
83:
  config:
    duration: 3600.0
    seed: 3
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id027
    task: *id024
  choices: *id028
  task: *id026
  timing:
    build_s: 0.3732557659968734
    run_s: 15.178026401001262
    rtf: 237.184987355307
84:
  config:
    duration: 3600.0
    seed: 4
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id027
    task: *id024
  choices: *id028
  task: *id026
  timing:
    build_s: 0.41553142100019613
    run_s: 11.779443965999235
    rtf: 305.6171420647033
85:
  config:
    duration: 3600.0
    seed: 5
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id027
    task: *id024
  choices: *id028
  task: *id026
  timing:
    build_s: 0.4158765619940823
    run_s: 10.90892233899649
    rtf: 330.00509932415224
86:
  config:
    duration: 3600.0
    seed: 6
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id027
    task: *id024
  choices: *id028
  task: *id026
  timing:
    build_s: 0.3912960860034218
    run_s: 14.441596900003788
    rtf: 249.27991169723452
87:
  config:
    duration: 3600.0
    seed: 7
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id027
    task: *id024
  choices: *id028
  task: *id026
  timing:
    build_s: 0.386771094003052
    run_s: 14.70365493400459
    rtf: 244.83708412351376
88:
  config:
    duration: 3600.0
    seed: 0
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: &id029
      Wmin: 0.0
      Wmax: 7.39
      theta0: 3.0
      w0: 1.0
      A_plus: 1.0
      A_minus: 1.5
      tau_plus: 20.0
      tau_minus: 20.0
      tau_c: 1000.0
      tau_n: 200.0
      b: 0.0
      lr: 0.0001
      _schema_: rstdp
    task: *id024
  choices: &id030
    experiment: rules/leaderboard
    rule: rstdp
    task: gym
    policy: learn
    network: feedforward
    decoder: argmax
    encoder: population_cartpole
    sensor: observation
    synapse: bench/gym/rstdp
    hydra/env: default
    hydra/callbacks: null
    hydra/job_logging: default
    hydra/hydra_logging: default
    hydra/hydra_help: default
    hydra/help: default
    hydra/sweeper: basic
    hydra/launcher: joblib
    hydra/output: default
  task: *id026
  timing:
    build_s: 6.127846682000381
    run_s: 13.647262070997385
    rtf: 263.7891748008984
89:
  config:
    duration: 3600.0
    seed: 1
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id029
    task: *id024
  choices: *id030
  task: *id026
  timing:
    build_s: 6.368168850000075
    run_s: 13.576955395001278
    rtf: 265.1551761984456
90:
  config:
    duration: 3600.0
    seed: 2
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id029
    task: *id024
  choices: *id030
  task: *id026
  timing:
    build_s: 0.355910792000941
    run_s: 12.426245791000838
    rtf: 289.70938291009355
91:
  config:
    duration: 3600.0
    seed: 3
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id029
    task: *id024
  choices: *id030
  task: *id026
  timing:
    build_s: 0.41140118800103664
    run_s: 12.41872642999806
    rtf: 289.88479779247075
92:
  config:
    duration: 3600.0
    seed: 4
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id029
    task: *id024
  choices: *id030
  task: *id026
  timing:
    build_s: 0.3763595069976873
    run_s: 12.696284953999566
    rtf: 283.54751118483154
93:
  config:
    duration: 3600.0
    seed: 5
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id029
    task: *id024
  choices: *id030
  task: *id026
  timing:
    build_s: 0.36372138699516654
    run_s: 12.202927141996042
    rtf: 295.0111852762521
94:
  config:
    duration: 3600.0
    seed: 6
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id029
    task: *id024
  choices: *id030
  task: *id026
  timing:
    build_s: 0.43175437999889255
    run_s: 11.914557939002407
    rtf: 302.1513696463189
95:
  config:
    duration: 3600.0
    seed: 7
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id029
    task: *id024
  choices: *id030
  task: *id026
  timing:
    build_s: 0.5556576559974928
    run_s: 13.199842369998805
    rtf: 272.73052958437154
96:
  config:
    duration: 3600.0
    seed: 0
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: &id031
      Wmin: 0.0
      Wmax: 7.39
      theta0: 3.0
      w0: 1.0
      gamma: 0.01
      A_plus: 1.0
      A_minus: -1.0
      tau_plus: 20.0
      tau_minus: 20.0
      _schema_: mstdp
    task: *id024
  choices: &id032
    experiment: rules/leaderboard
    rule: mstdp
    task: gym
    policy: learn
    network: feedforward
    decoder: argmax
    encoder: population_cartpole
    sensor: observation
    synapse: bench/gym/mstdp
    hydra/env: default
    hydra/callbacks: null
    hydra/job_logging: default
    hydra/hydra_logging: default
    hydra/hydra_help: default
    hydra/help: default
    hydra/sweeper: basic
    hydra/launcher: joblib
    hydra/output: default
  task: *id026
  timing:
    build_s: 4.795921755998279
    run_s: 12.866111949995684
    rtf: 279.8048092532886
97:
  config:
    duration: 3600.0
    seed: 1
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id031
    task: *id024
  choices: *id032
  task: *id026
  timing:
    build_s: 3.033713605997036
    run_s: 11.545707618999586
    rtf: 311.8041889503463
98:
  config:
    duration: 3600.0
    seed: 2
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id031
    task: *id024
  choices: *id032
  task: *id026
  timing:
    build_s: 0.36155754799983697
    run_s: 11.82077757499792
    rtf: 304.5484932915366
99:
  config:
    duration: 3600.0
    seed: 3
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id031
    task: *id024
  choices: *id032
  task: *id026
  timing:
    build_s: 0.3997007379948627
    run_s: 11.418192337994697
    rtf: 315.286333723841
100:
  config:
    duration: 3600.0
    seed: 4
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id031
    task: *id024
  choices: *id032
  task: *id026
  timing:
    build_s: 0.35981836300197756
    run_s: 11.469384163996438
    rtf: 313.87910183536843
101:
  config:
    duration: 3600.0
    seed: 5
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id031
    task: *id024
  choices: *id032
  task: *id026
  timing:
    build_s: 0.343148623003799
    run_s: 11.086916111999017
    rtf: 324.7070658452836
102:
  config:
    duration: 3600.0
    seed: 6
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id031
    task: *id024
  choices: *id032
  task: *id026
  timing:
    build_s: 0.31722209799772827
    run_s: 11.72524427499593
    rtf: 307.029850770529
103:
  config:
    duration: 3600.0
    seed: 7
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id031
    task: *id024
  choices: *id032
  task: *id026
  timing:
    build_s: 0.40235917500103824
    run_s: 11.690725578002457
    rtf: 307.9364044584063
104:
  config:
    duration: 3600.0
    seed: 0
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: &id033
      Wmin: 0.0
      Wmax: 7.39
      theta0: 3.0
      w0: 1.0
      gamma: 0.01
      A_plus: 1.0
      A_minus: -1.0
      tau_plus: 20.0
      tau_minus: 20.0
      tau_z: 25.0
      _schema_: mstdpet
    task: *id024
  choices: &id034
    experiment: rules/leaderboard
    rule: mstdpet
    task: gym
    policy: learn
    network: feedforward
    decoder: argmax
    encoder: population_cartpole
    sensor: observation
    synapse: bench/gym/mstdpet
    hydra/env: default
    hydra/callbacks: null
    hydra/job_logging: default
    hydra/hydra_logging: default
    hydra/hydra_help: default
    hydra/help: default
    hydra/sweeper: basic
    hydra/launcher: joblib
    hydra/output: default
  task: *id026
  timing:
    build_s: 3.9657844850007677
    run_s: 11.625603098000283
    rtf: 309.6613543102323
105:
  config:
    duration: 3600.0
    seed: 1
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id033
    task: *id024
  choices: *id034
  task: *id026
  timing:
    build_s: 4.361761025997112
    run_s: 11.733722814999055
    rtf: 306.80799749233637
106:
  config:
    duration: 3600.0
    seed: 2
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id033
    task: *id024
  choices: *id034
  task: *id026
  timing:
    build_s: 0.3333916369956569
    run_s: 11.224971492003533
    rtf: 320.7135093897187
107:
  config:
    duration: 3600.0
    seed: 3
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id033
    task: *id024
  choices: *id034
  task: *id026
  timing:
    build_s: 0.3512899959969218
    run_s: 11.490610070002731
    rtf: 313.29929203655803
108:
  config:
    duration: 3600.0
    seed: 4
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id033
    task: *id024
  choices: *id034
  task: *id026
  timing:
    build_s: 0.3181651049962966
    run_s: 11.181112621998182
    rtf: 321.9715355444334
109:
  config:
    duration: 3600.0
    seed: 5
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id033
    task: *id024
  choices: *id034
  task: *id026
  timing:
    build_s: 0.32491893399856053
    run_s: 11.029787270999805
    rtf: 326.38888779526525
110:
  config:
    duration: 3600.0
    seed: 6
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id033
    task: *id024
  choices: *id034
  task: *id026
  timing:
    build_s: 0.31548741000005975
    run_s: 11.221803669999645
    rtf: 320.80404415060616
111:
  config:
    duration: 3600.0
    seed: 7
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id033
    task: *id024
  choices: *id034
  task: *id026
  timing:
    build_s: 0.31842345100449165
    run_s: 12.096208468996338
    rtf: 297.6139183800545
112:
  config:
    duration: 3600.0
    seed: 0
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: &id035
      Wmin: 0.0
      Wmax: 7.39
      theta0: 3.0
      w0: 1.0
      baseline_tau: 0.0
      tau_r: 2.0
      tau_m: 20.0
      psp_cutoff: 0.0001
      eta: 1.0e-06
      tau_e: 1000.0
      _schema_: rmax
    task: *id024
  choices: &id036
    experiment: rules/leaderboard
    rule: rmax
    task: gym
    policy: learn
    network: feedforward
    decoder: argmax
    encoder: population_cartpole
    sensor: observation
    synapse: bench/gym/rmax
    hydra/env: default
    hydra/callbacks: null
    hydra/job_logging: default
    hydra/hydra_logging: default
    hydra/hydra_help: default
    hydra/help: default
    hydra/sweeper: basic
    hydra/launcher: joblib
    hydra/output: default
  task: *id026
  timing:
    build_s: 4.189953959998093
    run_s: 10.71670586700202
    rtf: 335.92412115040105
113:
  config:
    duration: 3600.0
    seed: 1
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id035
    task: *id024
  choices: *id036
  task: *id026
  timing:
    build_s: 2.263574062999396
    run_s: 10.366587147997052
    rtf: 347.2695447986045
114:
  config:
    duration: 3600.0
    seed: 2
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id035
    task: *id024
  choices: *id036
  task: *id026
  timing:
    build_s: 0.3112359050064697
    run_s: 11.276782862994878
    rtf: 319.2399857066961
115:
  config:
    duration: 3600.0
    seed: 3
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id035
    task: *id024
  choices: *id036
  task: *id026
  timing:
    build_s: 0.3212647710024612
    run_s: 10.39272544800042
    rtf: 346.39614199494196
116:
  config:
    duration: 3600.0
    seed: 4
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id035
    task: *id024
  choices: *id036
  task: *id026
  timing:
    build_s: 0.34876530800102046
    run_s: 10.761693075000949
    rtf: 334.51985434918964
117:
  config:
    duration: 3600.0
    seed: 5
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id035
    task: *id024
  choices: *id036
  task: *id026
  timing:
    build_s: 0.3019468440033961
    run_s: 10.579415473999688
    rtf: 340.2834503330998
118:
  config:
    duration: 3600.0
    seed: 6
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id035
    task: *id024
  choices: *id036
  task: *id026
  timing:
    build_s: 0.31421760900411755
    run_s: 10.220367816000362
    rtf: 352.2378122599529
119:
  config:
    duration: 3600.0
    seed: 7
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id035
    task: *id024
  choices: *id036
  task: *id026
  timing:
    build_s: 0.3761098339964519
    run_s: 10.307454371002677
    rtf: 349.26179349652585
120:
  config:
    duration: 3600.0
    seed: 0
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: &id037
      Wmin: 0.0
      Wmax: 7.39
      theta0: 3.0
      w0: 1.0
      baseline_tau: 5.0
      tau_r: 2.0
      tau_m: 20.0
      psp_cutoff: 0.0001
      eta: 0.1
      tau_a: 20.0
      tau_abar: 1000.0
      tau_e: 0.0
      _schema_: eh
    task: *id024
  choices: &id038
    experiment: rules/leaderboard
    rule: eh
    task: gym
    policy: learn
    network: feedforward
    decoder: argmax
    encoder: population_cartpole
    sensor: observation
    synapse: bench/gym/eh
    hydra/env: default
    hydra/callbacks: null
    hydra/job_logging: default
    hydra/hydra_logging: default
    hydra/hydra_help: default
    hydra/help: default
    hydra/sweeper: basic
    hydra/launcher: joblib
    hydra/output: default
  task: *id026
  timing:
    build_s: 1.4038654920004774
    run_s: 11.662376565000159
    rtf: 308.6849391232936
121:
  config:
    duration: 3600.0
    seed: 1
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id037
    task: *id024
  choices: *id038
  task: *id026
  timing:
    build_s: 1.7820009010029025
    run_s: 11.474758062999172
    rtf: 313.73210487185327
122:
  config:
    duration: 3600.0
    seed: 2
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id037
    task: *id024
  choices: *id038
  task: *id026
  timing:
    build_s: 0.347219422001217
    run_s: 11.52819553000154
    rtf: 312.27784006882814
123:
  config:
    duration: 3600.0
    seed: 3
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id037
    task: *id024
  choices: *id038
  task: *id026
  timing:
    build_s: 0.3355962979985634
    run_s: 11.469890820000728
    rtf: 313.8652369491144
124:
  config:
    duration: 3600.0
    seed: 4
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id037
    task: *id024
  choices: *id038
  task: *id026
  timing:
    build_s: 0.3611615370027721
    run_s: 11.415430105997075
    rtf: 315.3626246731384
125:
  config:
    duration: 3600.0
    seed: 5
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id037
    task: *id024
  choices: *id038
  task: *id026
  timing:
    build_s: 0.35041635299421614
    run_s: 11.198207522000303
    rtf: 321.4800219523832
126:
  config:
    duration: 3600.0
    seed: 6
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id037
    task: *id024
  choices: *id038
  task: *id026
  timing:
    build_s: 0.3374970740042045
    run_s: 12.772832675000245
    rtf: 281.848207958297
127:
  config:
    duration: 3600.0
    seed: 7
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id037
    task: *id024
  choices: *id038
  task: *id026
  timing:
    build_s: 0.3474179280019598
    run_s: 12.10881911800243
    rtf: 297.3039703473484
128:
  config:
    duration: 3600.0
    seed: 0
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse:
      theta0: 3.0
      w0: 1.0
      update_ms: 100.0
      _schema_: static
    task: *id024
  choices: &id039
    experiment: rules/leaderboard
    rule: static
    task: gym
    policy: learn
    network: feedforward
    decoder: argmax
    encoder: population_cartpole
    sensor: observation
    synapse: bench/gym/static
    hydra/env: default
    hydra/callbacks: null
    hydra/job_logging: default
    hydra/hydra_logging: default
    hydra/hydra_help: default
    hydra/help: default
    hydra/sweeper: basic
    hydra/launcher: joblib
    hydra/output: default
  task: *id026
  timing:
    build_s: 3.691911510999489
    run_s: 10.362085394997848
    rtf: 347.42041420907896
129:
  config:
    duration: 3600.0
    seed: 1
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse:
      theta0: 3.0
      w0: 1.0
      update_ms: 100.0
      _schema_: static
    task: *id024
  choices: *id039
  task: *id026
  timing:
    build_s: 4.60543493500154
    run_s: 9.947786664000887
    rtf: 361.8895460462278
130:
  config:
    duration: 3600.0
    seed: 2
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse:
      theta0: 3.0
      w0: 1.0
      update_ms: 100.0
      _schema_: static
    task: *id024
  choices: *id039
  task: *id026
  timing:
    build_s: 0.30552558400086127
    run_s: 9.980460245002178
    rtf: 360.7048083581855
131:
  config:
    duration: 3600.0
    seed: 3
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse:
      theta0: 3.0
      w0: 1.0
      update_ms: 100.0
      _schema_: static
    task: *id024
  choices: *id039
  task: *id026
  timing:
    build_s: 0.30724028300028294
    run_s: 9.827503779000835
    rtf: 366.3188619364757
132:
  config:
    duration: 3600.0
    seed: 4
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse:
      theta0: 3.0
      w0: 1.0
      update_ms: 100.0
      _schema_: static
    task: *id024
  choices: *id039
  task: *id026
  timing:
    build_s: 0.3359250430003158
    run_s: 10.354992000000493
    rtf: 347.6584047578046
133:
  config:
    duration: 3600.0
    seed: 5
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse:
      theta0: 3.0
      w0: 1.0
      update_ms: 100.0
      _schema_: static
    task: *id024
  choices: *id039
  task: *id026
  timing:
    build_s: 0.3381799420021707
    run_s: 10.554144911999174
    rtf: 341.098215915825
134:
  config:
    duration: 3600.0
    seed: 6
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse:
      theta0: 3.0
      w0: 1.0
      update_ms: 100.0
      _schema_: static
    task: *id024
  choices: *id039
  task: *id026
  timing:
    build_s: 0.3207058369953302
    run_s: 10.470094673997664
    rtf: 343.83643243843346
135:
  config:
    duration: 3600.0
    seed: 7
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: learn
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse:
      theta0: 3.0
      w0: 1.0
      update_ms: 100.0
      _schema_: static
    task: *id024
  choices: *id039
  task: *id026
  timing:
    build_s: 0.33858086099644424
    run_s: 10.467726290000428
    rtf: 343.914227432465
136:
  config:
    duration: 3600.0
    seed: 0
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: random
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id023
    task: *id024
  choices: &id040
    experiment: rules/leaderboard
    rule: random
    task: gym
    policy: random
    network: feedforward
    decoder: argmax
    encoder: population_cartpole
    sensor: observation
    synapse: bench/gym/random
    hydra/env: default
    hydra/callbacks: null
    hydra/job_logging: default
    hydra/hydra_logging: default
    hydra/hydra_help: default
    hydra/help: default
    hydra/sweeper: basic
    hydra/launcher: joblib
    hydra/output: default
  task: *id026
  timing:
    build_s: 0.4363653609980247
    run_s: 10.716285093003535
    rtf: 335.9373111816868
137:
  config:
    duration: 3600.0
    seed: 1
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: random
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id023
    task: *id024
  choices: *id040
  task: *id026
  timing:
    build_s: 0.396109499000886
    run_s: 11.205875060004473
    rtf: 321.26005159998306
138:
  config:
    duration: 3600.0
    seed: 2
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: random
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id023
    task: *id024
  choices: *id040
  task: *id026
  timing:
    build_s: 0.38502192300074967
    run_s: 11.188139063000563
    rtf: 321.7693290839836
139:
  config:
    duration: 3600.0
    seed: 3
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: random
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id023
    task: *id024
  choices: *id040
  task: *id026
  timing:
    build_s: 0.38009557199984556
    run_s: 12.313248054000724
    rtf: 292.36802379127874
140:
  config:
    duration: 3600.0
    seed: 4
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: random
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id023
    task: *id024
  choices: *id040
  task: *id026
  timing:
    build_s: 0.5450709789947723
    run_s: 11.032883587002289
    rtf: 326.29728861103166
141:
  config:
    duration: 3600.0
    seed: 5
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: random
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id023
    task: *id024
  choices: *id040
  task: *id026
  timing:
    build_s: 0.37563067900191527
    run_s: 12.234103533999587
    rtf: 294.2594028238605
142:
  config:
    duration: 3600.0
    seed: 6
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: random
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id023
    task: *id024
  choices: *id040
  task: *id026
  timing:
    build_s: 0.3297423210024135
    run_s: 10.996504258997447
    rtf: 327.37676585306144
143:
  config:
    duration: 3600.0
    seed: 7
    dt: 1.0
    control_dt: 20.0
    reward_tau: 0.2
    reward_norm_tau: 0.0
    metrics_bin: 100.0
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
    network: *id021
    policy:
      _schema_: random
    decoder:
      n_actions: 2
      tau_ms: 20.0
      _schema_: argmax
    encoder: *id022
    sensor:
      _schema_: observation
    synapse: *id023
    task: *id024
  choices: *id040
  task: *id026
  timing:
    build_s: 0.3322804090057616
    run_s: 11.399284626997542
    rtf: 315.80929135447025
144:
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
    network: &id042
      n_motor: 8
      synapses_per_pair: 1
      theta_init_mean: 0.8
      theta_init_std: 0.6
      theta_init_min: 0.0
      motor: *id020
      exploration: *id041
      count_weight_changes: true
      _schema_: feedforward
    policy:
      _schema_: learn
    decoder: &id043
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
    sensor: *id003
    synapse: &id044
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
      baseline_tau: 0.0
      T_lambda: 0.0
      _schema_: spore
    task: &id045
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
  choices: &id046
    experiment: rules/leaderboard
    rule: spore
    task: lane_following
    policy: learn
    network: feedforward
    decoder: steering
    encoder: pooled
    sensor: dvs
    synapse: bench/lane_following/spore
    hydra/env: default
    hydra/callbacks: null
    hydra/job_logging: default
    hydra/hydra_logging: default
    hydra/hydra_help: default
    hydra/help: default
    hydra/sweeper: basic
    hydra/launcher: joblib
    hydra/output: default
  task: &id047
    performance: time_on_lane_s
    per_episode:
      time_on_lane_s: resets
      distance_on_lane_m: resets
    criterion:
    - 60.0
    - 0.0
  timing:
    build_s: 5.369057599004009
    run_s: 20.252436535003653
    rtf: 177.75638964614836
145:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id044
    task: *id045
  choices: *id046
  task: *id047
  timing:
    build_s: 4.009272616000089
    run_s: 21.699378739998792
    rtf: 165.9033672408356
146:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id044
    task: *id045
  choices: *id046
  task: *id047
  timing:
    build_s: 0.3722732590031228
    run_s: 31.418509299997822
    rtf: 114.58213900683855
147:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id044
    task: *id045
  choices: *id046
  task: *id047
  timing:
    build_s: 0.43878391600446776
    run_s: 25.923711802999605
    rtf: 138.86900253163006
148:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id044
    task: *id045
  choices: *id046
  task: *id047
  timing:
    build_s: 0.716952554997988
    run_s: 22.665984308994666
    rtf: 158.82831078160555
149:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id044
    task: *id045
  choices: *id046
  task: *id047
  timing:
    build_s: 0.37790966899774503
    run_s: 22.021628174996295
    rtf: 163.4756509097496
150:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id044
    task: *id045
  choices: *id046
  task: *id047
  timing:
    build_s: 0.41238297300151316
    run_s: 26.41870580700197
    rtf: 136.2670838722865
151:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id044
    task: *id045
  choices: *id046
  task: *id047
  timing:
    build_s: 0.44867757400061237
    run_s: 28.108719344003475
    rtf: 128.0741379904951
152:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: &id048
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
    task: *id045
  choices: &id049
    experiment: rules/leaderboard
    rule: spore_baseline
    task: lane_following
    policy: learn
    network: feedforward
    decoder: steering
    encoder: pooled
    sensor: dvs
    synapse: bench/lane_following/spore_baseline
    hydra/env: default
    hydra/callbacks: null
    hydra/job_logging: default
    hydra/hydra_logging: default
    hydra/hydra_help: default
    hydra/help: default
    hydra/sweeper: basic
    hydra/launcher: joblib
    hydra/output: default
  task: *id047
  timing:
    build_s: 7.233180857998377
    run_s: 29.269697657000506
    rtf: 122.9940958798725
153:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id048
    task: *id045
  choices: *id049
  task: *id047
  timing:
    build_s: 3.6127839619948645
    run_s: 30.67066880100174
    rtf: 117.37598626745368
154:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id048
    task: *id045
  choices: *id049
  task: *id047
  timing:
    build_s: 0.7438511200016364
    run_s: 27.192680209001992
    rtf: 132.3885682591979
155:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id048
    task: *id045
  choices: *id049
  task: *id047
  timing:
    build_s: 0.8064201589950244
    run_s: 30.79781881099916
    rtf: 116.89139487742855
156:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id048
    task: *id045
  choices: *id049
  task: *id047
  timing:
    build_s: 0.5159282300010091
    run_s: 26.66122250999615
    rtf: 135.02756667104234
157:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id048
    task: *id045
  choices: *id049
  task: *id047
  timing:
    build_s: 0.5660448470007395
    run_s: 27.059174718997383
    rtf: 133.041751545828
158:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id048
    task: *id045
  choices: *id049
  task: *id047
  timing:
    build_s: 0.608857685001567
    run_s: 23.97354524500406
    rtf: 150.16552467350309
159:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id048
    task: *id045
  choices: *id049
  task: *id047
  timing:
    build_s: 0.6265063310056576
    run_s: 23.816844961998868
    rtf: 151.15352204475468
160:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: &id050
      Wmin: 0.0
      Wmax: 7.39
      theta0: 3.0
      w0: 1.0
      A_plus: 1.0
      A_minus: 1.5
      tau_plus: 20.0
      tau_minus: 20.0
      tau_c: 1000.0
      tau_n: 200.0
      b: 0.0
      lr: 1.0e-08
      _schema_: rstdp
    task: *id045
  choices: &id051
    experiment: rules/leaderboard
    rule: rstdp
    task: lane_following
    policy: learn
    network: feedforward
    decoder: steering
    encoder: pooled
    sensor: dvs
    synapse: bench/lane_following/rstdp
    hydra/env: default
    hydra/callbacks: null
    hydra/job_logging: default
    hydra/hydra_logging: default
    hydra/hydra_help: default
    hydra/help: default
    hydra/sweeper: basic
    hydra/launcher: joblib
    hydra/output: default
  task: *id047
  timing:
    build_s: 1.7759449129953282
    run_s: 26.53202327100007
    rtf: 135.6850913037928
161:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id050
    task: *id045
  choices: *id051
  task: *id047
  timing:
    build_s: 1.3961936849955237
    run_s: 27.491008543001954
    rtf: 130.95190721609256
162:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id050
    task: *id045
  choices: *id051
  task: *id047
  timing:
    build_s: 0.4378898860013578
    run_s: 28.423353900005168
    rtf: 126.65641122666194
163:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id050
    task: *id045
  choices: *id051
  task: *id047
  timing:
    build_s: 0.6697972820038558
    run_s: 31.54501933499705
    rtf: 114.12261193341686
164:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id050
    task: *id045
  choices: *id051
  task: *id047
  timing:
    build_s: 0.4314162959999521
    run_s: 28.041093257998
    rtf: 128.3830115636876
165:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id050
    task: *id045
  choices: *id051
  task: *id047
  timing:
    build_s: 0.4880359969974961
    run_s: 29.28595869200217
    rtf: 122.92580338109744
166:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id050
    task: *id045
  choices: *id051
  task: *id047
  timing:
    build_s: 0.5063932409975678
    run_s: 28.691281138002523
    rtf: 125.4736581013695
167:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id050
    task: *id045
  choices: *id051
  task: *id047
  timing:
    build_s: 0.40918293799768435
    run_s: 29.247746765002375
    rtf: 123.08640487504944
168:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: &id052
      Wmin: 0.0
      Wmax: 7.39
      theta0: 3.0
      w0: 1.0
      gamma: 1.0e-08
      A_plus: 1.0
      A_minus: -1.0
      tau_plus: 20.0
      tau_minus: 20.0
      _schema_: mstdp
    task: *id045
  choices: &id053
    experiment: rules/leaderboard
    rule: mstdp
    task: lane_following
    policy: learn
    network: feedforward
    decoder: steering
    encoder: pooled
    sensor: dvs
    synapse: bench/lane_following/mstdp
    hydra/env: default
    hydra/callbacks: null
    hydra/job_logging: default
    hydra/hydra_logging: default
    hydra/hydra_help: default
    hydra/help: default
    hydra/sweeper: basic
    hydra/launcher: joblib
    hydra/output: default
  task: *id047
  timing:
    build_s: 2.6919251500003156
    run_s: 30.13905632699607
    rtf: 119.44634101816314
169:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id052
    task: *id045
  choices: *id053
  task: *id047
  timing:
    build_s: 1.7011328439984936
    run_s: 24.28021908699884
    rtf: 148.26884333707133
170:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id052
    task: *id045
  choices: *id053
  task: *id047
  timing:
    build_s: 0.5950776419995236
    run_s: 26.884098941001866
    rtf: 133.9081517256848
171:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id052
    task: *id045
  choices: *id053
  task: *id047
  timing:
    build_s: 0.5056715739992796
    run_s: 31.894387559004826
    rtf: 112.87252320929431
172:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id052
    task: *id045
  choices: *id053
  task: *id047
  timing:
    build_s: 0.5992829519964289
    run_s: 30.121310114998778
    rtf: 119.51671379019452
173:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id052
    task: *id045
  choices: *id053
  task: *id047
  timing:
    build_s: 0.6402131950017065
    run_s: 32.74808889900305
    rtf: 109.93007900713238
174:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id052
    task: *id045
  choices: *id053
  task: *id047
  timing:
    build_s: 0.524775933001365
    run_s: 27.52863297300064
    rtf: 130.7729302624938
175:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id052
    task: *id045
  choices: *id053
  task: *id047
  timing:
    build_s: 0.6165915550009231
    run_s: 29.019765120996453
    rtf: 124.05338172069901
176:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: &id054
      Wmin: 0.0
      Wmax: 7.39
      theta0: 3.0
      w0: 1.0
      gamma: 1.0e-08
      A_plus: 1.0
      A_minus: -1.0
      tau_plus: 20.0
      tau_minus: 20.0
      tau_z: 25.0
      _schema_: mstdpet
    task: *id045
  choices: &id055
    experiment: rules/leaderboard
    rule: mstdpet
    task: lane_following
    policy: learn
    network: feedforward
    decoder: steering
    encoder: pooled
    sensor: dvs
    synapse: bench/lane_following/mstdpet
    hydra/env: default
    hydra/callbacks: null
    hydra/job_logging: default
    hydra/hydra_logging: default
    hydra/hydra_help: default
    hydra/help: default
    hydra/sweeper: basic
    hydra/launcher: joblib
    hydra/output: default
  task: *id047
  timing:
    build_s: 2.1954331230008393
    run_s: 34.86112637199403
    rtf: 103.26688706455822
177:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id054
    task: *id045
  choices: *id055
  task: *id047
  timing:
    build_s: 2.2035081639987766
    run_s: 25.033680082997307
    rtf: 143.8062637240896
178:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id054
    task: *id045
  choices: *id055
  task: *id047
  timing:
    build_s: 0.48203168700274546
    run_s: 30.4345833749976
    rtf: 118.28648861864973
179:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id054
    task: *id045
  choices: *id055
  task: *id047
  timing:
    build_s: 0.5715828199972748
    run_s: 25.503698487998918
    rtf: 141.1559974995009
180:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id054
    task: *id045
  choices: *id055
  task: *id047
  timing:
    build_s: 0.6601404419998289
    run_s: 28.28697320500214
    rtf: 127.26706296605083
181:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id054
    task: *id045
  choices: *id055
  task: *id047
  timing:
    build_s: 0.46631448300468037
    run_s: 24.106197010994947
    rtf: 149.3391926714124
182:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id054
    task: *id045
  choices: *id055
  task: *id047
  timing:
    build_s: 0.4503160390013363
    run_s: 23.627824773997418
    rtf: 152.36273480247849
183:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id054
    task: *id045
  choices: *id055
  task: *id047
  timing:
    build_s: 0.4294545079974341
    run_s: 26.355126745002053
    rtf: 136.59581434882298
184:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: &id056
      Wmin: 0.0
      Wmax: 7.39
      theta0: 3.0
      w0: 1.0
      baseline_tau: 0.0
      tau_r: 2.0
      tau_m: 20.0
      psp_cutoff: 0.0001
      eta: 1.0e-10
      tau_e: 1000.0
      _schema_: rmax
    task: *id045
  choices: &id057
    experiment: rules/leaderboard
    rule: rmax
    task: lane_following
    policy: learn
    network: feedforward
    decoder: steering
    encoder: pooled
    sensor: dvs
    synapse: bench/lane_following/rmax
    hydra/env: default
    hydra/callbacks: null
    hydra/job_logging: default
    hydra/hydra_logging: default
    hydra/hydra_help: default
    hydra/help: default
    hydra/sweeper: basic
    hydra/launcher: joblib
    hydra/output: default
  task: *id047
  timing:
    build_s: 2.702840924001066
    run_s: 36.87238282099861
    rtf: 97.63404815676357
185:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id056
    task: *id045
  choices: *id057
  task: *id047
  timing:
    build_s: 1.823959412999102
    run_s: 32.75929496200115
    rtf: 109.89247491973767
186:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id056
    task: *id045
  choices: *id057
  task: *id047
  timing:
    build_s: 0.525134026996966
    run_s: 27.395352585001092
    rtf: 131.40915010420395
187:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id056
    task: *id045
  choices: *id057
  task: *id047
  timing:
    build_s: 0.4641124359986861
    run_s: 29.792579874003422
    rtf: 120.83545685619889
188:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id056
    task: *id045
  choices: *id057
  task: *id047
  timing:
    build_s: 0.6677976790015236
    run_s: 23.752784652002447
    rtf: 151.56117704694077
189:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id056
    task: *id045
  choices: *id057
  task: *id047
  timing:
    build_s: 0.6321046350058168
    run_s: 26.603487950997078
    rtf: 135.32060181849482
190:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id056
    task: *id045
  choices: *id057
  task: *id047
  timing:
    build_s: 0.4808959119982319
    run_s: 29.595578459993703
    rtf: 121.63979172991525
191:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id056
    task: *id045
  choices: *id057
  task: *id047
  timing:
    build_s: 0.4754998999997042
    run_s: 29.412984442002198
    rtf: 122.39492415666409
192:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: &id058
      Wmin: 0.0
      Wmax: 7.39
      theta0: 3.0
      w0: 1.0
      baseline_tau: 5.0
      tau_r: 2.0
      tau_m: 20.0
      psp_cutoff: 0.0001
      eta: 1.0e-06
      tau_a: 20.0
      tau_abar: 1000.0
      tau_e: 0.0
      _schema_: eh
    task: *id045
  choices: &id059
    experiment: rules/leaderboard
    rule: eh
    task: lane_following
    policy: learn
    network: feedforward
    decoder: steering
    encoder: pooled
    sensor: dvs
    synapse: bench/lane_following/eh
    hydra/env: default
    hydra/callbacks: null
    hydra/job_logging: default
    hydra/hydra_logging: default
    hydra/hydra_help: default
    hydra/help: default
    hydra/sweeper: basic
    hydra/launcher: joblib
    hydra/output: default
  task: *id047
  timing:
    build_s: 1.918297349999193
    run_s: 26.058777721998922
    rtf: 138.1492270437867
193:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id058
    task: *id045
  choices: *id059
  task: *id047
  timing:
    build_s: 1.9530169910067343
    run_s: 27.170236056997965
    rtf: 132.49792870580467
194:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id058
    task: *id045
  choices: *id059
  task: *id047
  timing:
    build_s: 0.3572566600050777
    run_s: 28.753591271000914
    rtf: 125.20175188101587
195:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id058
    task: *id045
  choices: *id059
  task: *id047
  timing:
    build_s: 0.5604519199987408
    run_s: 25.00225037099881
    rtf: 143.98703902972653
196:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id058
    task: *id045
  choices: *id059
  task: *id047
  timing:
    build_s: 0.5493787160012289
    run_s: 26.702968186000362
    rtf: 134.81647339442145
197:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id058
    task: *id045
  choices: *id059
  task: *id047
  timing:
    build_s: 0.48665675899974303
    run_s: 30.602687701000832
    rtf: 117.63672639388028
198:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id058
    task: *id045
  choices: *id059
  task: *id047
  timing:
    build_s: 0.5153655200047069
    run_s: 26.506691133996355
    rtf: 135.81476397039964
199:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id058
    task: *id045
  choices: *id059
  task: *id047
  timing:
    build_s: 0.3832729939967976
    run_s: 28.975280673999805
    rtf: 124.24383530580823
200:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse:
      theta0: 3.0
      w0: 1.0
      update_ms: 100.0
      _schema_: static
    task: *id045
  choices: &id060
    experiment: rules/leaderboard
    rule: static
    task: lane_following
    policy: learn
    network: feedforward
    decoder: steering
    encoder: pooled
    sensor: dvs
    synapse: bench/lane_following/static
    hydra/env: default
    hydra/callbacks: null
    hydra/job_logging: default
    hydra/hydra_logging: default
    hydra/hydra_help: default
    hydra/help: default
    hydra/sweeper: basic
    hydra/launcher: joblib
    hydra/output: default
  task: *id047
  timing:
    build_s: 0.38241178799944464
    run_s: 26.317030321995844
    rtf: 136.79354987827446
201:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse:
      theta0: 3.0
      w0: 1.0
      update_ms: 100.0
      _schema_: static
    task: *id045
  choices: *id060
  task: *id047
  timing:
    build_s: 0.5919150570043712
    run_s: 24.292291912999644
    rtf: 148.19515642628664
202:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse:
      theta0: 3.0
      w0: 1.0
      update_ms: 100.0
      _schema_: static
    task: *id045
  choices: *id060
  task: *id047
  timing:
    build_s: 0.5178707489976659
    run_s: 23.774106569995638
    rtf: 151.4252487007616
203:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse:
      theta0: 3.0
      w0: 1.0
      update_ms: 100.0
      _schema_: static
    task: *id045
  choices: *id060
  task: *id047
  timing:
    build_s: 0.7759860139994998
    run_s: 23.883227732003434
    rtf: 150.7333950166214
204:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse:
      theta0: 3.0
      w0: 1.0
      update_ms: 100.0
      _schema_: static
    task: *id045
  choices: *id060
  task: *id047
  timing:
    build_s: 0.4850676280038897
    run_s: 22.780023293998966
    rtf: 158.03320099977083
205:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse:
      theta0: 3.0
      w0: 1.0
      update_ms: 100.0
      _schema_: static
    task: *id045
  choices: *id060
  task: *id047
  timing:
    build_s: 0.6294134650015621
    run_s: 24.760408695998194
    rtf: 145.39339976976373
206:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse:
      theta0: 3.0
      w0: 1.0
      update_ms: 100.0
      _schema_: static
    task: *id045
  choices: *id060
  task: *id047
  timing:
    build_s: 0.4486012900015339
    run_s: 21.06398378000449
    rtf: 170.90784144153156
207:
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
    network: *id042
    policy:
      _schema_: learn
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse:
      theta0: 3.0
      w0: 1.0
      update_ms: 100.0
      _schema_: static
    task: *id045
  choices: *id060
  task: *id047
  timing:
    build_s: 0.47661289099778514
    run_s: 22.71098847599933
    rtf: 158.51357609574907
208:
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
    network: *id042
    policy:
      _schema_: random
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id048
    task: *id045
  choices: &id061
    experiment: rules/leaderboard
    rule: random
    task: lane_following
    policy: random
    network: feedforward
    decoder: steering
    encoder: pooled
    sensor: dvs
    synapse: bench/lane_following/random
    hydra/env: default
    hydra/callbacks: null
    hydra/job_logging: default
    hydra/hydra_logging: default
    hydra/hydra_help: default
    hydra/help: default
    hydra/sweeper: basic
    hydra/launcher: joblib
    hydra/output: default
  task: *id047
  timing:
    build_s: 0.6454096900051809
    run_s: 26.545995444001164
    rtf: 135.61367504918803
209:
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
    network: *id042
    policy:
      _schema_: random
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id048
    task: *id045
  choices: *id061
  task: *id047
  timing:
    build_s: 0.5064980079987436
    run_s: 25.410738628001127
    rtf: 141.67238712349013
210:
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
    network: *id042
    policy:
      _schema_: random
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id048
    task: *id045
  choices: *id061
  task: *id047
  timing:
    build_s: 0.6019589600036852
    run_s: 30.741960746003315
    rtf: 117.10378624655641
211:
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
    network: *id042
    policy:
      _schema_: random
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id048
    task: *id045
  choices: *id061
  task: *id047
  timing:
    build_s: 0.47224781700060703
    run_s: 25.795877379998274
    rtf: 139.55718376888333
212:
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
    network: *id042
    policy:
      _schema_: random
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id048
    task: *id045
  choices: *id061
  task: *id047
  timing:
    build_s: 0.5003921650059056
    run_s: 30.23559418199875
    rtf: 119.06496622260258
213:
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
    network: *id042
    policy:
      _schema_: random
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id048
    task: *id045
  choices: *id061
  task: *id047
  timing:
    build_s: 0.42343190099927597
    run_s: 31.06948238000041
    rtf: 115.86932656198158
214:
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
    network: *id042
    policy:
      _schema_: random
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id048
    task: *id045
  choices: *id061
  task: *id047
  timing:
    build_s: 0.777279403002467
    run_s: 29.25691634300165
    rtf: 123.04782765874545
215:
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
    network: *id042
    policy:
      _schema_: random
    decoder: *id043
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id048
    task: *id045
  choices: *id061
  task: *id047
  timing:
    build_s: 0.7836923130016658
    run_s: 27.643437136001012
    rtf: 130.2298257010737
216:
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
    network: *id001
    policy: &id062
      learning_rate: 0.0003
      n_steps: 2048
      batch_size: 64
      n_epochs: 10
      gamma: 0.99
      gae_lambda: 0.95
      clip_range: 0.2
      ent_coef: 0.0
      hidden:
      - 64
      - 64
      episode_s: 250.0
      threads: 1
      _schema_: ppo
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    synapse: &id063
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
    task: *id004
  choices: &id064
    experiment: rules/leaderboard
    rule: ppo
    task: reaching
    policy: ppo
    network: feedforward
    decoder: circular
    encoder: pixel_axis
    sensor: dvs
    synapse: bench/reaching/ppo
    hydra/env: default
    hydra/callbacks: null
    hydra/job_logging: default
    hydra/hydra_logging: default
    hydra/hydra_help: default
    hydra/help: default
    hydra/sweeper: basic
    hydra/launcher: joblib
    hydra/output: default
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.017367938000461436
    run_s: 206.30713379600002
    rtf: 17.449711669009666
217:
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
    policy: *id062
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    synapse: *id063
    task: *id004
  choices: *id064
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.01706481499968504
    run_s: 212.73870351000005
    rtf: 16.92216761972876
218:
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
    policy: *id062
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    synapse: *id063
    task: *id004
  choices: *id064
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.013045638000221516
    run_s: 229.94456832000014
    rtf: 15.655947110653619
219:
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
    policy: *id062
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    synapse: *id063
    task: *id004
  choices: *id064
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.012199915000564943
    run_s: 224.97088874400015
    rtf: 16.00207040163551
220:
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
    policy: *id062
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    synapse: *id063
    task: *id004
  choices: *id064
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.013755275999756122
    run_s: 294.8426136279995
    rtf: 12.209903974539074
221:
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
    policy: *id062
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    synapse: *id063
    task: *id004
  choices: *id064
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.01227479699991818
    run_s: 312.722304422
    rtf: 11.511810795375874
222:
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
    policy: *id062
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    synapse: *id063
    task: *id004
  choices: *id064
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.006337087000247266
    run_s: 265.73493719399994
    rtf: 13.547334189526678
223:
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
    policy: *id062
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    encoder:
      _schema_: pixel_axis
    sensor: *id003
    synapse: *id063
    task: *id004
  choices: *id064
  task:
    performance: reaches
    per_episode: {}
    criterion:
    - 60.0
    - 3600.0
  timing:
    build_s: 0.01446955200026423
    run_s: 275.702422198
    rtf: 13.057556663084387
