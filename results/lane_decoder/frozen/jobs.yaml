0:
  config:
    duration: 1000.0
    seed: 100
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
    decoder: &id006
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
    encoder:
      window: 8
      _schema_: pooled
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
    task: &id004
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
      start: random
      start_s: 6.0
      _schema_: lane_following
  choices: &id005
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
    build_s: 4.491167450003559
    run_s: 29.98832064000453
    rtf: 33.34631545409036
1:
  config:
    duration: 1000.0
    seed: 100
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
    decoder: &id007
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
    synapse: *id003
    task: *id004
  choices: *id005
  timing:
    build_s: 0.8015206799973384
    run_s: 21.641998901999614
    rtf: 46.20645276474924
2:
  config:
    duration: 1000.0
    seed: 101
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
    decoder: *id006
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id003
    task: *id004
  choices: *id005
  timing:
    build_s: 0.8683954790030839
    run_s: 23.626880661999166
    rtf: 42.32467308341608
3:
  config:
    duration: 1000.0
    seed: 101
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
    decoder: *id007
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id003
    task: *id004
  choices: *id005
  timing:
    build_s: 0.7850862209961633
    run_s: 21.0343587249954
    rtf: 47.54126394220362
4:
  config:
    duration: 1000.0
    seed: 102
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
    decoder: *id006
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id003
    task: *id004
  choices: *id005
  timing:
    build_s: 0.7802561610005796
    run_s: 25.447461595998902
    rtf: 39.29665032512436
5:
  config:
    duration: 1000.0
    seed: 102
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
    decoder: *id007
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id003
    task: *id004
  choices: *id005
  timing:
    build_s: 1.1259012629961944
    run_s: 23.234367532997567
    rtf: 43.03969103440388
6:
  config:
    duration: 1000.0
    seed: 103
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
    decoder: *id006
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id003
    task: *id004
  choices: *id005
  timing:
    build_s: 0.880727540999942
    run_s: 23.7250241560032
    rtf: 42.149588275423
7:
  config:
    duration: 1000.0
    seed: 103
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
    decoder: *id007
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id003
    task: *id004
  choices: *id005
  timing:
    build_s: 0.8930356400014716
    run_s: 21.888026815999183
    rtf: 45.68707852957509
8:
  config:
    duration: 1000.0
    seed: 104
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
    decoder: *id006
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id003
    task: *id004
  choices: *id005
  timing:
    build_s: 1.0223695520035108
    run_s: 26.742210894997697
    rtf: 37.3940660301597
9:
  config:
    duration: 1000.0
    seed: 104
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
    decoder: *id007
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id003
    task: *id004
  choices: *id005
  timing:
    build_s: 1.179704659996787
    run_s: 40.37269593200472
    rtf: 24.769215354956472
10:
  config:
    duration: 1000.0
    seed: 105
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
    decoder: *id006
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id003
    task: *id004
  choices: *id005
  timing:
    build_s: 1.6797186360054184
    run_s: 46.60977087900392
    rtf: 21.454728936469955
11:
  config:
    duration: 1000.0
    seed: 105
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
    decoder: *id007
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id003
    task: *id004
  choices: *id005
  timing:
    build_s: 1.5703063050023047
    run_s: 35.54995454500022
    rtf: 28.129431184902625
12:
  config:
    duration: 1000.0
    seed: 106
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
    decoder: *id006
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id003
    task: *id004
  choices: *id005
  timing:
    build_s: 1.321429296003771
    run_s: 37.3631319720007
    rtf: 26.764351573882593
13:
  config:
    duration: 1000.0
    seed: 106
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
    decoder: *id007
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id003
    task: *id004
  choices: *id005
  timing:
    build_s: 1.9016087310010334
    run_s: 50.83422783699643
    rtf: 19.671784987205296
14:
  config:
    duration: 1000.0
    seed: 107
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
    decoder: *id006
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id003
    task: *id004
  choices: *id005
  timing:
    build_s: 1.7000301079970086
    run_s: 43.03590200200415
    rtf: 23.236413168554726
15:
  config:
    duration: 1000.0
    seed: 107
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
    decoder: *id007
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id002
    synapse: *id003
    task: *id004
  choices: *id005
  timing:
    build_s: 1.4436640410058317
    run_s: 41.078660460996616
    rtf: 24.343539657274864
