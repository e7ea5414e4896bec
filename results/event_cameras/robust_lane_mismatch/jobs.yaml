0:
  config:
    duration: 1000.0
    seed: 0
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1000.0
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
    policy: &id002
      path: results/kaiser2019/as_stated/lane_following/snapshots.parquet
      t_s: 18000.0
      job: 10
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
    task: &id006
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
  choices: &id007
    experiment: event_cameras/robust_lane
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
    build_s: 13.73828455300827
    run_s: 31.806029066006886
    rtf: 31.44057995811754
1:
  config:
    duration: 1000.0
    seed: 1
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1000.0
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
    policy: *id002
    decoder: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id004
    synapse: *id005
    task: *id006
  choices: *id007
  timing:
    build_s: 2.065208682004595
    run_s: 43.448494398006005
    rtf: 23.01575725132361
2:
  config:
    duration: 1000.0
    seed: 2
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1000.0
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
    policy: *id002
    decoder: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id004
    synapse: *id005
    task: *id006
  choices: *id007
  timing:
    build_s: 1.7707740740006557
    run_s: 40.5583074719907
    rtf: 24.655861211432292
3:
  config:
    duration: 1000.0
    seed: 3
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1000.0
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
    policy: *id002
    decoder: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id004
    synapse: *id005
    task: *id006
  choices: *id007
  timing:
    build_s: 1.3906356880033854
    run_s: 40.322603925000294
    rtf: 24.799985681976086
4:
  config:
    duration: 1000.0
    seed: 0
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1000.0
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
    policy: *id002
    decoder: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: &id008
      model: log
      contrast_threshold: 0.2
      log_eps: 1.0
      intensity_threshold: 10
      noise:
        threshold_sigma: 0.03
        shot_rate_hz: 0.0
        leak_rate_hz: 0.0
        refractory_s: 0.0
        cutoff_hz: 0.0
      record: false
      _schema_: dvs
    synapse: *id005
    task: *id006
  choices: *id007
  timing:
    build_s: 1.1721811769966735
    run_s: 36.75218536199827
    rtf: 27.20926633750599
5:
  config:
    duration: 1000.0
    seed: 1
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1000.0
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
    policy: *id002
    decoder: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id008
    synapse: *id005
    task: *id006
  choices: *id007
  timing:
    build_s: 1.5120422990003135
    run_s: 39.810448122996604
    rtf: 25.119034001085446
6:
  config:
    duration: 1000.0
    seed: 2
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1000.0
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
    policy: *id002
    decoder: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id008
    synapse: *id005
    task: *id006
  choices: *id007
  timing:
    build_s: 1.64547403799952
    run_s: 33.15065689900075
    rtf: 30.165314764249594
7:
  config:
    duration: 1000.0
    seed: 3
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1000.0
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
    policy: *id002
    decoder: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id008
    synapse: *id005
    task: *id006
  choices: *id007
  timing:
    build_s: 1.3641210189962294
    run_s: 40.313174868002534
    rtf: 24.80578627891008
8:
  config:
    duration: 1000.0
    seed: 0
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1000.0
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
    policy: *id002
    decoder: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: &id009
      model: log
      contrast_threshold: 0.2
      log_eps: 1.0
      intensity_threshold: 10
      noise:
        threshold_sigma: 0.06
        shot_rate_hz: 0.0
        leak_rate_hz: 0.0
        refractory_s: 0.0
        cutoff_hz: 0.0
      record: false
      _schema_: dvs
    synapse: *id005
    task: *id006
  choices: *id007
  timing:
    build_s: 1.7620450599933974
    run_s: 33.655386540995096
    rtf: 29.712925708992103
9:
  config:
    duration: 1000.0
    seed: 1
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1000.0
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
    policy: *id002
    decoder: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id009
    synapse: *id005
    task: *id006
  choices: *id007
  timing:
    build_s: 1.2699816770036705
    run_s: 43.98976580699673
    rtf: 22.732560213833793
10:
  config:
    duration: 1000.0
    seed: 2
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1000.0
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
    policy: *id002
    decoder: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id009
    synapse: *id005
    task: *id006
  choices: *id007
  timing:
    build_s: 1.5094168439973146
    run_s: 43.819104601003346
    rtf: 22.821096165828603
11:
  config:
    duration: 1000.0
    seed: 3
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1000.0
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
    policy: *id002
    decoder: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id009
    synapse: *id005
    task: *id006
  choices: *id007
  timing:
    build_s: 1.2281811660068342
    run_s: 43.386057534007705
    rtf: 23.048879221537025
12:
  config:
    duration: 1000.0
    seed: 0
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1000.0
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
    policy: *id002
    decoder: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: &id010
      model: log
      contrast_threshold: 0.2
      log_eps: 1.0
      intensity_threshold: 10
      noise:
        threshold_sigma: 0.1
        shot_rate_hz: 0.0
        leak_rate_hz: 0.0
        refractory_s: 0.0
        cutoff_hz: 0.0
      record: false
      _schema_: dvs
    synapse: *id005
    task: *id006
  choices: *id007
  timing:
    build_s: 2.1319548879982904
    run_s: 49.22027032999904
    rtf: 20.31683274584769
13:
  config:
    duration: 1000.0
    seed: 1
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1000.0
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
    policy: *id002
    decoder: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id010
    synapse: *id005
    task: *id006
  choices: *id007
  timing:
    build_s: 1.1710371319932165
    run_s: 30.65082853200147
    rtf: 32.62554547117494
14:
  config:
    duration: 1000.0
    seed: 2
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1000.0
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
    policy: *id002
    decoder: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id010
    synapse: *id005
    task: *id006
  choices: *id007
  timing:
    build_s: 1.4932808960002149
    run_s: 48.78657744199154
    rtf: 20.497441149443716
15:
  config:
    duration: 1000.0
    seed: 3
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1000.0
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
    policy: *id002
    decoder: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id010
    synapse: *id005
    task: *id006
  choices: *id007
  timing:
    build_s: 1.333485732000554
    run_s: 38.65656103400397
    rtf: 25.868829850652183
16:
  config:
    duration: 1000.0
    seed: 0
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1000.0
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
    policy: *id002
    decoder: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: &id011
      model: log
      contrast_threshold: 0.2
      log_eps: 1.0
      intensity_threshold: 10
      noise:
        threshold_sigma: 0.2
        shot_rate_hz: 0.0
        leak_rate_hz: 0.0
        refractory_s: 0.0
        cutoff_hz: 0.0
      record: false
      _schema_: dvs
    synapse: *id005
    task: *id006
  choices: *id007
  timing:
    build_s: 1.1161132919951342
    run_s: 42.046524669000064
    rtf: 23.783178464147287
17:
  config:
    duration: 1000.0
    seed: 1
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1000.0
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
    policy: *id002
    decoder: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id011
    synapse: *id005
    task: *id006
  choices: *id007
  timing:
    build_s: 1.3314000590034993
    run_s: 44.64683202099695
    rtf: 22.398005742707795
18:
  config:
    duration: 1000.0
    seed: 2
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1000.0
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
    policy: *id002
    decoder: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id011
    synapse: *id005
    task: *id006
  choices: *id007
  timing:
    build_s: 1.371781068999553
    run_s: 43.746468084005755
    rtf: 22.858988252027878
19:
  config:
    duration: 1000.0
    seed: 3
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1000.0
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
    policy: *id002
    decoder: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id011
    synapse: *id005
    task: *id006
  choices: *id007
  timing:
    build_s: 1.873847274997388
    run_s: 42.184714713992435
    rtf: 23.705268763339664
20:
  config:
    duration: 1000.0
    seed: 0
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1000.0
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
    policy: *id002
    decoder: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: &id012
      model: log
      contrast_threshold: 0.2
      log_eps: 1.0
      intensity_threshold: 10
      noise:
        threshold_sigma: 0.4
        shot_rate_hz: 0.0
        leak_rate_hz: 0.0
        refractory_s: 0.0
        cutoff_hz: 0.0
      record: false
      _schema_: dvs
    synapse: *id005
    task: *id006
  choices: *id007
  timing:
    build_s: 1.2196293640008662
    run_s: 42.503054504995816
    rtf: 23.52772081080572
21:
  config:
    duration: 1000.0
    seed: 1
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1000.0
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
    policy: *id002
    decoder: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id012
    synapse: *id005
    task: *id006
  choices: *id007
  timing:
    build_s: 1.116833783002221
    run_s: 39.10613959899638
    rtf: 25.571432267522106
22:
  config:
    duration: 1000.0
    seed: 2
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1000.0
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
    policy: *id002
    decoder: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id012
    synapse: *id005
    task: *id006
  choices: *id007
  timing:
    build_s: 1.2699647450062912
    run_s: 43.68103738500213
    rtf: 22.893229187440262
23:
  config:
    duration: 1000.0
    seed: 3
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1000.0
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
    policy: *id002
    decoder: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id012
    synapse: *id005
    task: *id006
  choices: *id007
  timing:
    build_s: 1.4315381349879317
    run_s: 44.295981524002855
    rtf: 22.575411258425905
