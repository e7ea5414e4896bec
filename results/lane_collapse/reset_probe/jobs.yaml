0:
  config:
    duration: 500.0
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
      _schema_: feedforward
    policy: &id002
      path: /work/main/results/kaiser2019/presets/lane_following/snapshots.parquet
      t_s: 18000.0
      job: 0
      learn: false
      keep: 1.0
      _schema_: file
    decoder: &id003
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
    sensor: &id004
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
    synapse: &id005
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
    task: &id008
      track: &id006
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
      start_s: 0.0
      _schema_: lane_following
  choices: &id007
    task: lane_following
    policy: file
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
    build_s: 0.9068738779969863
    run_s: 7.414328819999355
    rtf: 67.4369875060442
1:
  config:
    duration: 500.0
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
    policy: *id002
    decoder: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id004
    synapse: *id005
    task: &id010
      track: *id006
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
  choices: *id007
  timing:
    build_s: 0.9564881879996392
    run_s: 7.388312968003447
    rtf: 67.67444776166752
2:
  config:
    duration: 500.0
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
    policy: *id002
    decoder: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id004
    synapse: *id005
    task: &id011
      track: *id006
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
      start_s: 15.6
      _schema_: lane_following
  choices: *id007
  timing:
    build_s: 0.5361313370012795
    run_s: 7.996087288003764
    rtf: 62.53058302028939
3:
  config:
    duration: 500.0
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
    policy: &id009
      path: /work/main/results/kaiser2019/presets/lane_following/snapshots.parquet
      t_s: 18000.0
      job: 20
      learn: false
      keep: 1.0
      _schema_: file
    decoder: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id004
    synapse: *id005
    task: *id008
  choices: *id007
  timing:
    build_s: 0.5266825319995405
    run_s: 7.482687981995696
    rtf: 66.82090730003227
4:
  config:
    duration: 500.0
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
    policy: *id009
    decoder: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id004
    synapse: *id005
    task: *id010
  choices: *id007
  timing:
    build_s: 0.5540891640048358
    run_s: 7.477647698004148
    rtf: 66.86594771420624
5:
  config:
    duration: 500.0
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
    policy: *id009
    decoder: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id004
    synapse: *id005
    task: *id011
  choices: *id007
  timing:
    build_s: 0.5533187880064361
    run_s: 7.312560357000621
    rtf: 68.37550400815893
6:
  config:
    duration: 500.0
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
    policy: &id012
      path: /work/main/results/kaiser2019/presets/lane_following/snapshots.parquet
      t_s: 18000.0
      job: 22
      learn: false
      keep: 1.0
      _schema_: file
    decoder: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id004
    synapse: *id005
    task: *id008
  choices: *id007
  timing:
    build_s: 0.532420365998405
    run_s: 8.313140856000246
    rtf: 60.145738976515815
7:
  config:
    duration: 500.0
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
    policy: *id012
    decoder: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id004
    synapse: *id005
    task: *id010
  choices: *id007
  timing:
    build_s: 0.5667913209981634
    run_s: 8.51787394600251
    rtf: 58.70009384614726
8:
  config:
    duration: 500.0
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
    policy: *id012
    decoder: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id004
    synapse: *id005
    task: *id011
  choices: *id007
  timing:
    build_s: 0.5422255689991289
    run_s: 7.681874608002545
    rtf: 65.08827929567194
9:
  config:
    duration: 500.0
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
    policy: &id013
      path: /work/main/results/kaiser2019/presets/lane_following/snapshots.parquet
      t_s: 18000.0
      job: 10
      learn: false
      keep: 1.0
      _schema_: file
    decoder: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id004
    synapse: *id005
    task: *id008
  choices: *id007
  timing:
    build_s: 0.5155828409988317
    run_s: 7.46309902700159
    rtf: 66.99629714023537
10:
  config:
    duration: 500.0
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
    policy: *id013
    decoder: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id004
    synapse: *id005
    task: *id010
  choices: *id007
  timing:
    build_s: 0.5159031619987218
    run_s: 7.6263934040034655
    rtf: 65.56178963145615
11:
  config:
    duration: 500.0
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
    policy: *id013
    decoder: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id004
    synapse: *id005
    task: *id011
  choices: *id007
  timing:
    build_s: 0.5159741649986245
    run_s: 7.896421707999252
    rtf: 63.319819848715625
