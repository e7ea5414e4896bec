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
  timing:
    build_s: 24.424829923002108
    run_s: 72.2746896940007
    rtf: 49.80996826471086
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
    build_s: 24.362405093001144
    run_s: 73.32041505799862
    rtf: 49.099558385645985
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
    build_s: 1.060303649996058
    run_s: 69.51741624600254
    rtf: 51.78558402200414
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
    build_s: 0.940030214995204
    run_s: 71.04781088200252
    rtf: 50.670104473436126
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
    build_s: 0.971506629997748
    run_s: 74.8406899210022
    rtf: 48.1021754850198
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
    build_s: 1.2108710739994422
    run_s: 75.64854892100266
    rtf: 47.588487173222106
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
    build_s: 30.75248329200258
    run_s: 67.38912893801171
    rtf: 53.421079285821925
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
    build_s: 31.350738135006395
    run_s: 72.06588408400421
    rtf: 49.95428899205107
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
      _schema_: spore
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
  timing:
    build_s: 15.885671209005523
    run_s: 72.99571938501322
    rtf: 49.31796042740443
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
    synapse: *id006
    task: *id004
  choices: *id007
  timing:
    build_s: 12.942039239002042
    run_s: 73.78303186201083
    rtf: 48.791706021687034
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
    synapse: *id006
    task: *id004
  choices: *id007
  timing:
    build_s: 1.2639012220024597
    run_s: 67.02156015000946
    rtf: 53.71405846032803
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
    synapse: *id006
    task: *id004
  choices: *id007
  timing:
    build_s: 0.8472753399983048
    run_s: 67.22815361099492
    rtf: 53.54899408409802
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
    synapse: *id006
    task: *id004
  choices: *id007
  timing:
    build_s: 0.7139416249992792
    run_s: 59.44663220900111
    rtf: 60.558518897137894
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
    synapse: *id006
    task: *id004
  choices: *id007
  timing:
    build_s: 0.6693494159990223
    run_s: 61.82177640599548
    rtf: 58.231908063561754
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
    synapse: *id006
    task: *id004
  choices: *id007
  timing:
    build_s: 0.7131817890040111
    run_s: 60.09099781799887
    rtf: 59.90913998305589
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
    synapse: *id006
    task: *id004
  choices: *id007
  timing:
    build_s: 0.66429535500356
    run_s: 62.940202626996324
    rtf: 57.197146652589375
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
  timing:
    build_s: 14.258101166997221
    run_s: 166.21009404900542
    rtf: 21.65933435389655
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
    synapse: *id008
    task: *id004
  choices: *id009
  timing:
    build_s: 8.775033411002369
    run_s: 182.39200465199247
    rtf: 19.73770729078213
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
    synapse: *id008
    task: *id004
  choices: *id009
  timing:
    build_s: 1.1264182729937602
    run_s: 156.47923070500838
    rtf: 23.00624807382042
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
    synapse: *id008
    task: *id004
  choices: *id009
  timing:
    build_s: 1.000047467998229
    run_s: 181.8465057930007
    rtf: 19.796915999573553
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
    synapse: *id008
    task: *id004
  choices: *id009
  timing:
    build_s: 0.6297545309935231
    run_s: 177.8079839830025
    rtf: 20.246559908941666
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
    synapse: *id008
    task: *id004
  choices: *id009
  timing:
    build_s: 0.6243186740030069
    run_s: 155.69400431000395
    rtf: 23.12227767507349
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
    synapse: *id008
    task: *id004
  choices: *id009
  timing:
    build_s: 0.6670016810094239
    run_s: 222.32538235399988
    rtf: 16.19248311588581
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
    synapse: *id008
    task: *id004
  choices: *id009
  timing:
    build_s: 0.6275217220099876
    run_s: 159.21676838200074
    rtf: 22.61068376518422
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
  timing:
    build_s: 18.083008606001385
    run_s: 249.68605874299828
    rtf: 14.41810575297469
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
    synapse: *id010
    task: *id004
  choices: *id011
  timing:
    build_s: 4.420109384998796
    run_s: 241.6479271959979
    rtf: 14.897706931622388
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
    synapse: *id010
    task: *id004
  choices: *id011
  timing:
    build_s: 0.6590267420106102
    run_s: 234.99565177100885
    rtf: 15.319432393191745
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
    synapse: *id010
    task: *id004
  choices: *id011
  timing:
    build_s: 0.6295687919919146
    run_s: 241.21281499600445
    rtf: 14.92458018890759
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
    synapse: *id010
    task: *id004
  choices: *id011
  timing:
    build_s: 0.750813049991848
    run_s: 242.05571972799953
    rtf: 14.872608687145904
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
    synapse: *id010
    task: *id004
  choices: *id011
  timing:
    build_s: 0.6304904910066398
    run_s: 240.34569994000776
    rtf: 14.978424830977168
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
    synapse: *id010
    task: *id004
  choices: *id011
  timing:
    build_s: 0.6899354019988095
    run_s: 238.7635779419943
    rtf: 15.07767654945509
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
    synapse: *id010
    task: *id004
  choices: *id011
  timing:
    build_s: 0.5850748280063272
    run_s: 242.70539259299403
    rtf: 14.83279774519488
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
  timing:
    build_s: 16.167488589999266
    run_s: 264.111121096008
    rtf: 13.630626325240394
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
    synapse: *id012
    task: *id004
  choices: *id013
  timing:
    build_s: 4.065511699009221
    run_s: 265.5650265889999
    rtf: 13.556001881119377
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
    synapse: *id012
    task: *id004
  choices: *id013
  timing:
    build_s: 0.6068380829965463
    run_s: 261.20695845299633
    rtf: 13.782174951697593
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
    synapse: *id012
    task: *id004
  choices: *id013
  timing:
    build_s: 0.6191171670070617
    run_s: 262.9478744280059
    rtf: 13.690926415857627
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
    synapse: *id012
    task: *id004
  choices: *id013
  timing:
    build_s: 0.7569070610043127
    run_s: 266.3278771389887
    rtf: 13.517173037508446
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
    synapse: *id012
    task: *id004
  choices: *id013
  timing:
    build_s: 0.6026973660045769
    run_s: 265.53916005599604
    rtf: 13.557322389815663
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
    synapse: *id012
    task: *id004
  choices: *id013
  timing:
    build_s: 0.6510873189981794
    run_s: 257.7408277790091
    rtf: 13.967519352761194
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
    synapse: *id012
    task: *id004
  choices: *id013
  timing:
    build_s: 0.5873609870031942
    run_s: 270.705274300999
    rtf: 13.298595711870526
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
    synapse: &id014
      Wmin: 0.0
      Wmax: 7.39
      theta0: 3.0
      w0: 1.0
      baseline_tau: 0.0
      tau_r: 2.0
      tau_m: 20.0
      psp_cutoff: 0.0001
      eta: 0.1
      tau_e: 1000.0
      _schema_: rmax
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
  timing:
    build_s: 15.868676579993917
    run_s: 137.23704289100715
    rtf: 26.231984631577195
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
    synapse: *id014
    task: *id004
  choices: *id015
  timing:
    build_s: 3.9303945289866533
    run_s: 137.29595628498646
    rtf: 26.22072854445507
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
    synapse: *id014
    task: *id004
  choices: *id015
  timing:
    build_s: 0.6013664089987287
    run_s: 136.37709839700256
    rtf: 26.397394007607986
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
    synapse: *id014
    task: *id004
  choices: *id015
  timing:
    build_s: 0.5698928589990828
    run_s: 137.1617907089967
    rtf: 26.24637649735692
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
    synapse: *id014
    task: *id004
  choices: *id015
  timing:
    build_s: 0.6128477660095086
    run_s: 136.9554038060014
    rtf: 26.28592884950661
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
    synapse: *id014
    task: *id004
  choices: *id015
  timing:
    build_s: 0.5928930139925797
    run_s: 137.89070028100105
    rtf: 26.107634471822447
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
    synapse: *id014
    task: *id004
  choices: *id015
  timing:
    build_s: 0.6344174179976108
    run_s: 136.35631470900262
    rtf: 26.401417548448293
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
    synapse: *id014
    task: *id004
  choices: *id015
  timing:
    build_s: 0.5805913280055393
    run_s: 141.71737318199303
    rtf: 25.402672369441188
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
  timing:
    build_s: 13.204827964000287
    run_s: 174.44590824999614
    rtf: 20.63676950703187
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
    synapse: *id016
    task: *id004
  choices: *id017
  timing:
    build_s: 3.8015356070100097
    run_s: 177.61971428499965
    rtf: 20.26802044182788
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
    synapse: *id016
    task: *id004
  choices: *id017
  timing:
    build_s: 0.6747694320074515
    run_s: 173.19434883099166
    rtf: 20.78589760173405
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
    synapse: *id016
    task: *id004
  choices: *id017
  timing:
    build_s: 0.57336177698744
    run_s: 174.33723913200083
    rtf: 20.6496329638112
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
    synapse: *id016
    task: *id004
  choices: *id017
  timing:
    build_s: 0.6744022939965362
    run_s: 176.98196171100426
    rtf: 20.34105603303504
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
    synapse: *id016
    task: *id004
  choices: *id017
  timing:
    build_s: 0.5963137209910201
    run_s: 176.27778466300515
    rtf: 20.422312470526073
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
    synapse: *id016
    task: *id004
  choices: *id017
  timing:
    build_s: 0.626440795007511
    run_s: 176.03404307900928
    rtf: 20.4505897667999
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
    synapse: *id016
    task: *id004
  choices: *id017
  timing:
    build_s: 0.583442806993844
    run_s: 181.5916947030055
    rtf: 19.824695209149436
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
    synapse:
      theta0: 3.0
      w0: 1.0
      update_ms: 100.0
      _schema_: static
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
  timing:
    build_s: 12.270880209005554
    run_s: 44.68496540399792
    rtf: 80.56401000766829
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
    synapse:
      theta0: 3.0
      w0: 1.0
      update_ms: 100.0
      _schema_: static
    task: *id004
  choices: *id018
  timing:
    build_s: 3.4664830359979533
    run_s: 45.57264091799152
    rtf: 78.9947636889914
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
    synapse:
      theta0: 3.0
      w0: 1.0
      update_ms: 100.0
      _schema_: static
    task: *id004
  choices: *id018
  timing:
    build_s: 0.6066312350012595
    run_s: 44.6874857419898
    rtf: 80.55946626277351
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
    synapse:
      theta0: 3.0
      w0: 1.0
      update_ms: 100.0
      _schema_: static
    task: *id004
  choices: *id018
  timing:
    build_s: 0.5898182870005257
    run_s: 44.80334392499935
    rtf: 80.35114535259662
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
    synapse:
      theta0: 3.0
      w0: 1.0
      update_ms: 100.0
      _schema_: static
    task: *id004
  choices: *id018
  timing:
    build_s: 0.5778953510016436
    run_s: 45.00383963700733
    rtf: 79.99317456103603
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
    synapse:
      theta0: 3.0
      w0: 1.0
      update_ms: 100.0
      _schema_: static
    task: *id004
  choices: *id018
  timing:
    build_s: 0.5836816549999639
    run_s: 45.59185475099366
    rtf: 78.96147282583495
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
    synapse:
      theta0: 3.0
      w0: 1.0
      update_ms: 100.0
      _schema_: static
    task: *id004
  choices: *id018
  timing:
    build_s: 0.6027626979921479
    run_s: 44.60842464400048
    rtf: 80.70224467082082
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
    synapse:
      theta0: 3.0
      w0: 1.0
      update_ms: 100.0
      _schema_: static
    task: *id004
  choices: *id018
  timing:
    build_s: 0.619146571989404
    run_s: 45.143078267996316
    rtf: 79.74644481770265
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
  timing:
    build_s: 0.8844733369915048
    run_s: 57.4560426530079
    rtf: 62.656595090290914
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
  choices: *id019
  timing:
    build_s: 0.8875136909919092
    run_s: 59.33739742000762
    rtf: 60.670001660472856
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
  choices: *id019
  timing:
    build_s: 0.6933321840042481
    run_s: 60.451365277011064
    rtf: 59.55200488034366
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
  choices: *id019
  timing:
    build_s: 0.7641248610016191
    run_s: 59.42894024099223
    rtf: 60.576547140189994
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
  choices: *id019
  timing:
    build_s: 0.731737025998882
    run_s: 59.928385060004075
    rtf: 60.07170052047044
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
  choices: *id019
  timing:
    build_s: 0.7408705289999489
    run_s: 58.84590800400474
    rtf: 61.176726166839046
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
  choices: *id019
  timing:
    build_s: 0.6770017500093672
    run_s: 57.05695364699932
    rtf: 63.09485119504496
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
  choices: *id019
  timing:
    build_s: 0.6950607360049617
    run_s: 58.74380419199588
    rtf: 61.283058690477475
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
    network: &id021
      n_motor: 20
      synapses_per_pair: 1
      theta_init_mean: 0.8
      theta_init_std: 0.6
      theta_init_min: 0.0
      motor: *id020
      exploration: &id040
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
  timing:
    build_s: 4.885817358008353
    run_s: 28.04195070399146
    rtf: 128.3790859630739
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
  timing:
    build_s: 6.911615239994717
    run_s: 28.139967869996326
    rtf: 127.93191579434699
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
  timing:
    build_s: 0.5644351610098965
    run_s: 30.735165357007645
    rtf: 117.12967729907452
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
  timing:
    build_s: 0.5420611799927428
    run_s: 28.84260303499468
    rtf: 124.81536412064217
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
  timing:
    build_s: 0.5514104989997577
    run_s: 28.94022245600354
    rtf: 124.39434442748016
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
  timing:
    build_s: 0.551420778996544
    run_s: 28.217515027994523
    rtf: 127.58033428629167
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
  timing:
    build_s: 0.6274847939930623
    run_s: 29.548783411009936
    rtf: 121.83242707239962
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
  timing:
    build_s: 0.6829063259938266
    run_s: 30.989991043999908
    rtf: 116.16653889601591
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
    synapse: &id026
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
      _schema_: spore
    task: *id024
  choices: &id027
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
  timing:
    build_s: 2.2970148870081175
    run_s: 27.833398147995467
    rtf: 129.3410161726612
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
    synapse: *id026
    task: *id024
  choices: *id027
  timing:
    build_s: 2.0473484179965453
    run_s: 28.360703650003416
    rtf: 126.93620173981708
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
    synapse: *id026
    task: *id024
  choices: *id027
  timing:
    build_s: 0.527894496000954
    run_s: 28.327038249000907
    rtf: 127.08705966205174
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
    synapse: *id026
    task: *id024
  choices: *id027
  timing:
    build_s: 0.6242462790105492
    run_s: 29.947097632000805
    rtf: 120.2119832859235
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
    synapse: *id026
    task: *id024
  choices: *id027
  timing:
    build_s: 0.5716438840026967
    run_s: 28.24624283799494
    rtf: 127.45057884857957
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
    synapse: *id026
    task: *id024
  choices: *id027
  timing:
    build_s: 0.5488499560015043
    run_s: 27.919932694989257
    rtf: 128.94013890821756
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
    synapse: *id026
    task: *id024
  choices: *id027
  timing:
    build_s: 0.5832969030016102
    run_s: 28.93381170000066
    rtf: 124.42190601523538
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
    synapse: *id026
    task: *id024
  choices: *id027
  timing:
    build_s: 0.5651137739914702
    run_s: 30.662455472003785
    rtf: 117.40742691944432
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
    synapse: &id028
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
  choices: &id029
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
  timing:
    build_s: 7.402215598005569
    run_s: 30.990252003000933
    rtf: 116.16556069474346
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
    synapse: *id028
    task: *id024
  choices: *id029
  timing:
    build_s: 3.06192918898887
    run_s: 31.083458957000403
    rtf: 115.81722629325436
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
    synapse: *id028
    task: *id024
  choices: *id029
  timing:
    build_s: 0.5206609969900455
    run_s: 32.8968910810072
    rtf: 109.43283336820956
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
    synapse: *id028
    task: *id024
  choices: *id029
  timing:
    build_s: 0.73669965499721
    run_s: 32.29888128800667
    rtf: 111.45896874566873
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
    synapse: *id028
    task: *id024
  choices: *id029
  timing:
    build_s: 0.6453032080025878
    run_s: 33.40763182799856
    rtf: 107.7598082538398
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
    synapse: *id028
    task: *id024
  choices: *id029
  timing:
    build_s: 0.5310541530052433
    run_s: 33.16851368700736
    rtf: 108.536669263241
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
    synapse: *id028
    task: *id024
  choices: *id029
  timing:
    build_s: 0.5383145029918524
    run_s: 33.47619079600554
    rtf: 107.53911703805801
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
    synapse: *id028
    task: *id024
  choices: *id029
  timing:
    build_s: 0.4990711380087305
    run_s: 33.862532417988405
    rtf: 106.31219058169475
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
    synapse: &id030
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
  choices: &id031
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
  timing:
    build_s: 6.780167032004101
    run_s: 33.05131977700512
    rtf: 108.92152035951791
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
    synapse: *id030
    task: *id024
  choices: *id031
  timing:
    build_s: 6.136567580004339
    run_s: 35.055330549992505
    rtf: 102.69479544248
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
    synapse: *id030
    task: *id024
  choices: *id031
  timing:
    build_s: 0.7434790319966851
    run_s: 31.081253498996375
    rtf: 115.82544443119855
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
    synapse: *id030
    task: *id024
  choices: *id031
  timing:
    build_s: 0.5962557029997697
    run_s: 31.9442029310012
    rtf: 112.69650420691114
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
    synapse: *id030
    task: *id024
  choices: *id031
  timing:
    build_s: 0.6999559700052487
    run_s: 30.350775676008197
    rtf: 118.61311349764752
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
    synapse: *id030
    task: *id024
  choices: *id031
  timing:
    build_s: 0.5705609120050212
    run_s: 32.00631013599923
    rtf: 112.47782030178122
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
    synapse: *id030
    task: *id024
  choices: *id031
  timing:
    build_s: 0.5268012849992374
    run_s: 32.64223852800205
    rtf: 110.2865539356852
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
    synapse: *id030
    task: *id024
  choices: *id031
  timing:
    build_s: 0.5333539870043751
    run_s: 34.00434041999688
    rtf: 105.86883778763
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
    synapse: &id032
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
  choices: &id033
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
  timing:
    build_s: 8.642960380995646
    run_s: 33.2168145129981
    rtf: 108.37884525595557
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
    synapse: *id032
    task: *id024
  choices: *id033
  timing:
    build_s: 1.8711469490081072
    run_s: 34.727676156006055
    rtf: 103.66371719857766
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
    synapse: *id032
    task: *id024
  choices: *id033
  timing:
    build_s: 0.7263351029978367
    run_s: 31.46906609099824
    rtf: 114.39805647838351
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
    synapse: *id032
    task: *id024
  choices: *id033
  timing:
    build_s: 0.5473457040061476
    run_s: 31.78221505500551
    rtf: 113.27089675057188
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
    synapse: *id032
    task: *id024
  choices: *id033
  timing:
    build_s: 0.5360387539985823
    run_s: 31.117322378995595
    rtf: 115.69118821194026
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
    synapse: *id032
    task: *id024
  choices: *id033
  timing:
    build_s: 0.5004640300030587
    run_s: 32.71442493000359
    rtf: 110.04319983318152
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
    synapse: *id032
    task: *id024
  choices: *id033
  timing:
    build_s: 0.5677209549903637
    run_s: 31.819776635005837
    rtf: 113.13718638865421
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
    synapse: *id032
    task: *id024
  choices: *id033
  timing:
    build_s: 0.5036059440026293
    run_s: 36.488653873006115
    rtf: 98.66080597353137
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
    synapse: &id034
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
  choices: &id035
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
  timing:
    build_s: 9.419844566000393
    run_s: 31.83514034500695
    rtf: 113.08258612921829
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
    synapse: *id034
    task: *id024
  choices: *id035
  timing:
    build_s: 2.0203985939879203
    run_s: 31.944555081994622
    rtf: 112.69526186104626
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
    synapse: *id034
    task: *id024
  choices: *id035
  timing:
    build_s: 0.5918214140110649
    run_s: 29.307911148003768
    rtf: 122.83372847079225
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
    synapse: *id034
    task: *id024
  choices: *id035
  timing:
    build_s: 0.5252223440038506
    run_s: 30.483177421992877
    rtf: 118.09792496902527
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
    synapse: *id034
    task: *id024
  choices: *id035
  timing:
    build_s: 0.5714205149997724
    run_s: 31.291435911989538
    rtf: 115.04745292371304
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
    synapse: *id034
    task: *id024
  choices: *id035
  timing:
    build_s: 0.4995432330033509
    run_s: 32.3553104409948
    rtf: 111.2645791659205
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
    synapse: *id034
    task: *id024
  choices: *id035
  timing:
    build_s: 0.5878269910026575
    run_s: 32.88404142600484
    rtf: 109.47559496604649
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
    synapse: *id034
    task: *id024
  choices: *id035
  timing:
    build_s: 0.5433876589959254
    run_s: 33.930979806013056
    rtf: 106.0977319423599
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
    synapse: &id036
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
  choices: &id037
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
  timing:
    build_s: 7.214273674006108
    run_s: 35.34150267900259
    rtf: 101.86324086719902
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
    synapse: *id036
    task: *id024
  choices: *id037
  timing:
    build_s: 3.527444891995401
    run_s: 38.81769320400781
    rtf: 92.74121419529152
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
    synapse: *id036
    task: *id024
  choices: *id037
  timing:
    build_s: 0.566816448001191
    run_s: 34.30367490000208
    rtf: 104.94502441777111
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
    synapse: *id036
    task: *id024
  choices: *id037
  timing:
    build_s: 0.5050062710070051
    run_s: 33.35450661400682
    rtf: 107.93144211847593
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
    synapse: *id036
    task: *id024
  choices: *id037
  timing:
    build_s: 0.5517462990101194
    run_s: 35.28836646300624
    rtf: 102.01662363073616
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
    synapse: *id036
    task: *id024
  choices: *id037
  timing:
    build_s: 0.7348039299977245
    run_s: 37.419859504996566
    rtf: 96.2055990487966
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
    synapse: *id036
    task: *id024
  choices: *id037
  timing:
    build_s: 0.6995172059978358
    run_s: 33.50810557299701
    rtf: 107.43669146432175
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
    synapse: *id036
    task: *id024
  choices: *id037
  timing:
    build_s: 0.578673539988813
    run_s: 36.54617731999315
    rtf: 98.50551450234892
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
  choices: &id038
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
  timing:
    build_s: 8.340733635996003
    run_s: 25.36118072598765
    rtf: 141.94922700547113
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
  choices: *id038
  timing:
    build_s: 1.6751300489995629
    run_s: 26.17449313600082
    rtf: 137.53847997340975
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
  choices: *id038
  timing:
    build_s: 0.5251795730000595
    run_s: 28.329471201999695
    rtf: 127.07614534456565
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
  choices: *id038
  timing:
    build_s: 0.4881663709966233
    run_s: 27.579833206997137
    rtf: 130.53015850315813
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
  choices: *id038
  timing:
    build_s: 0.5673722409992479
    run_s: 27.153746326992405
    rtf: 132.578391086367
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
  choices: *id038
  timing:
    build_s: 0.523780068004271
    run_s: 26.950410908990307
    rtf: 133.57866832372068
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
  choices: *id038
  timing:
    build_s: 0.7794102339976234
    run_s: 30.17715813399991
    rtf: 119.29552756473655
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
  choices: *id038
  timing:
    build_s: 0.5601312679937109
    run_s: 29.39375681200181
    rtf: 122.4749875636883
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
  choices: &id039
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
  timing:
    build_s: 0.6834498259995598
    run_s: 29.83148583000002
    rtf: 120.6778643382108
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
  choices: *id039
  timing:
    build_s: 0.6384109089995036
    run_s: 30.626898493006593
    rtf: 117.54373368305744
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
  choices: *id039
  timing:
    build_s: 0.5742527980037266
    run_s: 32.13941388000967
    rtf: 112.01199914349269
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
  choices: *id039
  timing:
    build_s: 0.5544368359987857
    run_s: 33.19881422599428
    rtf: 108.43760790652703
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
  choices: *id039
  timing:
    build_s: 0.7007202430104371
    run_s: 29.853890269005205
    rtf: 120.58729926188475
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
  choices: *id039
  timing:
    build_s: 0.5483496780070709
    run_s: 31.05406357499305
    rtf: 115.92685740809061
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
  choices: *id039
  timing:
    build_s: 0.5489637889986625
    run_s: 32.27338446000067
    rtf: 111.54702428131782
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
  choices: *id039
  timing:
    build_s: 0.6007046670129057
    run_s: 31.28329460999521
    rtf: 115.07739337818266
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
    network: &id041
      n_motor: 8
      synapses_per_pair: 1
      theta_init_mean: 0.8
      theta_init_std: 0.6
      theta_init_min: 0.0
      motor: *id020
      exploration: *id040
      count_weight_changes: true
      _schema_: feedforward
    policy:
      _schema_: learn
    decoder: &id042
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
    synapse: &id043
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
      _schema_: spore
    task: &id044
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
  choices: &id045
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
  task: &id046
    performance: time_on_lane_s
    per_episode:
      time_on_lane_s: resets
      distance_on_lane_m: resets
    criterion:
    - 60.0
    - 0.0
  timing:
    build_s: 5.066350316999888
    run_s: 19.21514795400003
    rtf: 187.35218737936313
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id043
    task: *id044
  choices: *id045
  task: *id046
  timing:
    build_s: 3.8861852940001427
    run_s: 21.361875331999954
    rtf: 168.5245299885831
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id043
    task: *id044
  choices: *id045
  task: *id046
  timing:
    build_s: 0.34104811299994253
    run_s: 19.270425493999937
    rtf: 186.81476447527848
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id043
    task: *id044
  choices: *id045
  task: *id046
  timing:
    build_s: 0.3432336139999279
    run_s: 19.576610920999883
    rtf: 183.89291254382903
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id043
    task: *id044
  choices: *id045
  task: *id046
  timing:
    build_s: 0.35265549400014606
    run_s: 19.070766148999837
    rtf: 188.7706016566514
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id043
    task: *id044
  choices: *id045
  task: *id046
  timing:
    build_s: 0.3132488389999253
    run_s: 20.13558428500005
    rtf: 178.7879581265397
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id043
    task: *id044
  choices: *id045
  task: *id046
  timing:
    build_s: 0.33349412999996275
    run_s: 19.08690043599995
    rtf: 188.61103258075428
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id043
    task: *id044
  choices: *id045
  task: *id046
  timing:
    build_s: 0.3587055620000683
    run_s: 21.218027627999845
    rtf: 169.66704272028326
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: &id047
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
    task: *id044
  choices: &id048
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
  task: *id046
  timing:
    build_s: 5.220313489000091
    run_s: 19.761744203999797
    rtf: 182.17015476150917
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id047
    task: *id044
  choices: *id048
  task: *id046
  timing:
    build_s: 1.4504888030000984
    run_s: 20.237324308000098
    rtf: 177.88912927470702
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id047
    task: *id044
  choices: *id048
  task: *id046
  timing:
    build_s: 0.35643374300002506
    run_s: 20.376854072000015
    rtf: 176.67103995934224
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id047
    task: *id044
  choices: *id048
  task: *id046
  timing:
    build_s: 0.3470914110000649
    run_s: 20.425238701000126
    rtf: 176.25253015151912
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id047
    task: *id044
  choices: *id048
  task: *id046
  timing:
    build_s: 0.3770045190001383
    run_s: 20.907181114999958
    rtf: 172.1896404971191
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id047
    task: *id044
  choices: *id048
  task: *id046
  timing:
    build_s: 0.37346167200007585
    run_s: 21.38097803200003
    rtf: 168.3739628099345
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id047
    task: *id044
  choices: *id048
  task: *id046
  timing:
    build_s: 0.3618826730000819
    run_s: 19.989895099000023
    rtf: 180.09099008128797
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id047
    task: *id044
  choices: *id048
  task: *id046
  timing:
    build_s: 0.360113943999977
    run_s: 20.219434182000214
    rtf: 178.04652531794383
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: &id049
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
    task: *id044
  choices: &id050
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
  task: *id046
  timing:
    build_s: 4.615043830999866
    run_s: 20.834608977000016
    rtf: 172.78941994899708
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id049
    task: *id044
  choices: *id050
  task: *id046
  timing:
    build_s: 2.517473778000067
    run_s: 20.676264842000137
    rtf: 174.11268560882638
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id049
    task: *id044
  choices: *id050
  task: *id046
  timing:
    build_s: 0.3328463139998803
    run_s: 21.30838282700006
    rtf: 168.9475935000757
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id049
    task: *id044
  choices: *id050
  task: *id046
  timing:
    build_s: 0.3136340739999923
    run_s: 20.61259003300006
    rtf: 174.6505409672691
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id049
    task: *id044
  choices: *id050
  task: *id046
  timing:
    build_s: 0.3339157590000923
    run_s: 20.77666532599983
    rtf: 173.271309111139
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id049
    task: *id044
  choices: *id050
  task: *id046
  timing:
    build_s: 0.3367133639999338
    run_s: 21.412331214999995
    rtf: 168.12741984292163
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id049
    task: *id044
  choices: *id050
  task: *id046
  timing:
    build_s: 0.3253671019999729
    run_s: 21.435132790000125
    rtf: 167.94857467267312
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id049
    task: *id044
  choices: *id050
  task: *id046
  timing:
    build_s: 0.3087041070000396
    run_s: 22.105973149999954
    rtf: 162.85191226697964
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: &id051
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
    task: *id044
  choices: &id052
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
  task: *id046
  timing:
    build_s: 4.1630291839999245
    run_s: 20.782179682999868
    rtf: 173.22533318989892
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id051
    task: *id044
  choices: *id052
  task: *id046
  timing:
    build_s: 3.1677781180001148
    run_s: 21.03377231799982
    rtf: 171.1533216949045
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id051
    task: *id044
  choices: *id052
  task: *id046
  timing:
    build_s: 0.34519762500008255
    run_s: 20.848661957000104
    rtf: 172.6729517426547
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id051
    task: *id044
  choices: *id052
  task: *id046
  timing:
    build_s: 0.4759911329999795
    run_s: 20.129599779000046
    rtf: 178.84111157319956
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id051
    task: *id044
  choices: *id052
  task: *id046
  timing:
    build_s: 0.37702197500016155
    run_s: 20.82205805300009
    rtf: 172.89357232779895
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id051
    task: *id044
  choices: *id052
  task: *id046
  timing:
    build_s: 0.35592812799995954
    run_s: 21.795154041999922
    rtf: 165.17433155382574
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id051
    task: *id044
  choices: *id052
  task: *id046
  timing:
    build_s: 0.412299578000102
    run_s: 21.778942574999974
    rtf: 165.29728142689703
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id051
    task: *id044
  choices: *id052
  task: *id046
  timing:
    build_s: 0.36255998399997225
    run_s: 21.44642293900006
    rtf: 167.86016065427134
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: &id053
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
    task: *id044
  choices: &id054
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
  task: *id046
  timing:
    build_s: 5.633213093999984
    run_s: 21.639301799999885
    rtf: 166.3639628151043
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id053
    task: *id044
  choices: *id054
  task: *id046
  timing:
    build_s: 4.474016980999977
    run_s: 22.465048920000072
    rtf: 160.24892769296443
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id053
    task: *id044
  choices: *id054
  task: *id046
  timing:
    build_s: 0.3636693999999352
    run_s: 23.071056000999988
    rtf: 156.03967151932542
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id053
    task: *id044
  choices: *id054
  task: *id046
  timing:
    build_s: 0.3280279640000572
    run_s: 22.629149149999876
    rtf: 159.08684750526822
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id053
    task: *id044
  choices: *id054
  task: *id046
  timing:
    build_s: 0.3896505900002012
    run_s: 21.591565745000025
    rtf: 166.7317712164369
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id053
    task: *id044
  choices: *id054
  task: *id046
  timing:
    build_s: 0.35730115599972123
    run_s: 21.658664964999844
    rtf: 166.2152309857306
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id053
    task: *id044
  choices: *id054
  task: *id046
  timing:
    build_s: 0.33942390899983366
    run_s: 24.67156476199989
    rtf: 145.91697100399813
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id053
    task: *id044
  choices: *id054
  task: *id046
  timing:
    build_s: 0.36405943099998694
    run_s: 28.71753764799996
    rtf: 125.35893725034336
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: &id055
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
    task: *id044
  choices: &id056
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
  task: *id046
  timing:
    build_s: 7.305032053999639
    run_s: 28.016486963999796
    rtf: 128.4957676751505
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id055
    task: *id044
  choices: *id056
  task: *id046
  timing:
    build_s: 1.6587696899996445
    run_s: 29.6332543540002
    rtf: 121.48513818274013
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id055
    task: *id044
  choices: *id056
  task: *id046
  timing:
    build_s: 0.5399240179999651
    run_s: 26.51395439299995
    rtf: 135.77755873904837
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id055
    task: *id044
  choices: *id056
  task: *id046
  timing:
    build_s: 0.4076771110003392
    run_s: 26.020433176000097
    rtf: 138.35280818155073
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id055
    task: *id044
  choices: *id056
  task: *id046
  timing:
    build_s: 0.5967782990001069
    run_s: 28.15124869400006
    rtf: 127.88065066425548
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id055
    task: *id044
  choices: *id056
  task: *id046
  timing:
    build_s: 0.6437323270001798
    run_s: 27.428994717000023
    rtf: 131.2479745299882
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id055
    task: *id044
  choices: *id056
  task: *id046
  timing:
    build_s: 0.5480209809998087
    run_s: 31.281420041000274
    rtf: 115.08428950097255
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id055
    task: *id044
  choices: *id056
  task: *id046
  timing:
    build_s: 0.450633612999809
    run_s: 30.515480959999877
    rtf: 117.97290708669907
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: &id057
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
    task: *id044
  choices: &id058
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
  task: *id046
  timing:
    build_s: 6.233644184000241
    run_s: 31.323590830000285
    rtf: 114.92935211476734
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id057
    task: *id044
  choices: *id058
  task: *id046
  timing:
    build_s: 7.4335875820002
    run_s: 31.51992225899994
    rtf: 114.2134796659305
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id057
    task: *id044
  choices: *id058
  task: *id046
  timing:
    build_s: 0.4488063459998557
    run_s: 35.27668093700004
    rtf: 102.05041700009058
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id057
    task: *id044
  choices: *id058
  task: *id046
  timing:
    build_s: 0.4376124819996221
    run_s: 32.69286147999992
    rtf: 110.11578176484565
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id057
    task: *id044
  choices: *id058
  task: *id046
  timing:
    build_s: 0.5863824159996511
    run_s: 32.12735250200012
    rtf: 112.05405113215843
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id057
    task: *id044
  choices: *id058
  task: *id046
  timing:
    build_s: 0.45867592400009016
    run_s: 32.56765054200014
    rtf: 110.53913745965006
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id057
    task: *id044
  choices: *id058
  task: *id046
  timing:
    build_s: 0.46611253199989733
    run_s: 34.8025395210002
    rtf: 103.44072730174544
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id057
    task: *id044
  choices: *id058
  task: *id046
  timing:
    build_s: 0.6617076599995926
    run_s: 30.38297214300019
    rtf: 118.48742062021702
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse:
      theta0: 3.0
      w0: 1.0
      update_ms: 100.0
      _schema_: static
    task: *id044
  choices: &id059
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
  task: *id046
  timing:
    build_s: 6.286704752999867
    run_s: 25.95538784099972
    rtf: 138.69952635858357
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse:
      theta0: 3.0
      w0: 1.0
      update_ms: 100.0
      _schema_: static
    task: *id044
  choices: *id059
  task: *id046
  timing:
    build_s: 4.617296276000161
    run_s: 25.610381315000268
    rtf: 140.56799684944332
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse:
      theta0: 3.0
      w0: 1.0
      update_ms: 100.0
      _schema_: static
    task: *id044
  choices: *id059
  task: *id046
  timing:
    build_s: 0.6373688210001092
    run_s: 29.403252476000034
    rtf: 122.43543475125571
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse:
      theta0: 3.0
      w0: 1.0
      update_ms: 100.0
      _schema_: static
    task: *id044
  choices: *id059
  task: *id046
  timing:
    build_s: 0.5540552609995757
    run_s: 27.470501414999944
    rtf: 131.04966471541223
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse:
      theta0: 3.0
      w0: 1.0
      update_ms: 100.0
      _schema_: static
    task: *id044
  choices: *id059
  task: *id046
  timing:
    build_s: 0.45291456699987975
    run_s: 26.378246717000366
    rtf: 136.47609102389117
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse:
      theta0: 3.0
      w0: 1.0
      update_ms: 100.0
      _schema_: static
    task: *id044
  choices: *id059
  task: *id046
  timing:
    build_s: 0.46544777000008253
    run_s: 34.3651187180003
    rtf: 104.75738581151286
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse:
      theta0: 3.0
      w0: 1.0
      update_ms: 100.0
      _schema_: static
    task: *id044
  choices: *id059
  task: *id046
  timing:
    build_s: 0.6396791080001094
    run_s: 26.35967831800008
    rtf: 136.57222810422877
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
    network: *id041
    policy:
      _schema_: learn
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse:
      theta0: 3.0
      w0: 1.0
      update_ms: 100.0
      _schema_: static
    task: *id044
  choices: *id059
  task: *id046
  timing:
    build_s: 0.5271971750003104
    run_s: 25.31748594999999
    rtf: 142.19421340293076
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
    network: *id041
    policy:
      _schema_: random
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id047
    task: *id044
  choices: &id060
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
  task: *id046
  timing:
    build_s: 0.5073010249998333
    run_s: 25.128911782999694
    rtf: 143.26127733217183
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
    network: *id041
    policy:
      _schema_: random
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id047
    task: *id044
  choices: *id060
  task: *id046
  timing:
    build_s: 0.7426794019997942
    run_s: 29.814082005000273
    rtf: 120.74830945310426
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
    network: *id041
    policy:
      _schema_: random
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id047
    task: *id044
  choices: *id060
  task: *id046
  timing:
    build_s: 0.700877612000113
    run_s: 31.176926064000327
    rtf: 115.47001114253155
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
    network: *id041
    policy:
      _schema_: random
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id047
    task: *id044
  choices: *id060
  task: *id046
  timing:
    build_s: 0.5390869889997703
    run_s: 27.06083148200014
    rtf: 133.03360624356966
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
    network: *id041
    policy:
      _schema_: random
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id047
    task: *id044
  choices: *id060
  task: *id046
  timing:
    build_s: 0.4517140449997896
    run_s: 29.921318198000336
    rtf: 120.31555482206632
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
    network: *id041
    policy:
      _schema_: random
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id047
    task: *id044
  choices: *id060
  task: *id046
  timing:
    build_s: 0.47087529800000993
    run_s: 29.53055871300012
    rtf: 121.90761559872507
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
    network: *id041
    policy:
      _schema_: random
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id047
    task: *id044
  choices: *id060
  task: *id046
  timing:
    build_s: 1.0686281719999897
    run_s: 34.979553313999986
    rtf: 102.91726620074247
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
    network: *id041
    policy:
      _schema_: random
    decoder: *id042
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id047
    task: *id044
  choices: *id060
  task: *id046
  timing:
    build_s: 0.7041289040002994
    run_s: 32.22539531499979
    rtf: 111.71313694713085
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
    policy: &id061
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
    sensor: *id002
    synapse: *id003
    task: *id004
  choices: &id062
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
    policy: *id061
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    encoder:
      _schema_: pixel_axis
    sensor: *id002
    synapse: *id003
    task: *id004
  choices: *id062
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
    policy: *id061
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    encoder:
      _schema_: pixel_axis
    sensor: *id002
    synapse: *id003
    task: *id004
  choices: *id062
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
    policy: *id061
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    encoder:
      _schema_: pixel_axis
    sensor: *id002
    synapse: *id003
    task: *id004
  choices: *id062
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
    policy: *id061
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    encoder:
      _schema_: pixel_axis
    sensor: *id002
    synapse: *id003
    task: *id004
  choices: *id062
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
    policy: *id061
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    encoder:
      _schema_: pixel_axis
    sensor: *id002
    synapse: *id003
    task: *id004
  choices: *id062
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
    policy: *id061
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    encoder:
      _schema_: pixel_axis
    sensor: *id002
    synapse: *id003
    task: *id004
  choices: *id062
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
    policy: *id061
    decoder:
      tau_ms: 100.0
      gain: 1.6
      _schema_: circular
    encoder:
      _schema_: pixel_axis
    sensor: *id002
    synapse: *id003
    task: *id004
  choices: *id062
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
