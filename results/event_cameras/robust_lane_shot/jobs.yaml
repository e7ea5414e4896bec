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
    sensor: &id007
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
      _schema_: lane_following
  choices: &id006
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
    build_s: 2.702775047000614
    run_s: 35.993194561000564
    rtf: 27.78302988097429
1:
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
        threshold_sigma: 0.0
        shot_rate_hz: 1.0
        leak_rate_hz: 0.0
        refractory_s: 0.0
        cutoff_hz: 0.0
      record: false
      _schema_: dvs
    synapse: *id004
    task: *id005
  choices: *id006
  timing:
    build_s: 1.323022463999223
    run_s: 57.88786603200424
    rtf: 17.27477740235119
2:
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
        threshold_sigma: 0.0
        shot_rate_hz: 3.0
        leak_rate_hz: 0.0
        refractory_s: 0.0
        cutoff_hz: 0.0
      record: false
      _schema_: dvs
    synapse: *id004
    task: *id005
  choices: *id006
  timing:
    build_s: 1.396453912006109
    run_s: 70.89397743099835
    rtf: 14.105570546853683
3:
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
        threshold_sigma: 0.0
        shot_rate_hz: 10.0
        leak_rate_hz: 0.0
        refractory_s: 0.0
        cutoff_hz: 0.0
      record: false
      _schema_: dvs
    synapse: *id004
    task: *id005
  choices: *id006
  timing:
    build_s: 1.0892527559917653
    run_s: 60.59481866599526
    rtf: 16.50306118600834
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
    sensor: &id011
      model: log
      contrast_threshold: 0.2
      log_eps: 1.0
      intensity_threshold: 10
      noise:
        threshold_sigma: 0.0
        shot_rate_hz: 30.0
        leak_rate_hz: 0.0
        refractory_s: 0.0
        cutoff_hz: 0.0
      record: false
      _schema_: dvs
    synapse: *id004
    task: *id005
  choices: *id006
  timing:
    build_s: 1.3165275810024468
    run_s: 90.30300752799667
    rtf: 11.07382829624993
5:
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
        threshold_sigma: 0.0
        shot_rate_hz: 100.0
        leak_rate_hz: 0.0
        refractory_s: 0.0
        cutoff_hz: 0.0
      record: false
      _schema_: dvs
    synapse: *id004
    task: *id005
  choices: *id006
  timing:
    build_s: 1.4743485809885897
    run_s: 113.42493238400493
    rtf: 8.816403756931125
6:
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
    sensor: *id007
    synapse: *id004
    task: *id005
  choices: *id006
  timing:
    build_s: 1.2893971580051584
    run_s: 32.46551034098957
    rtf: 30.801918389603834
7:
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
    synapse: *id004
    task: *id005
  choices: *id006
  timing:
    build_s: 0.9659010140021564
    run_s: 53.55664339599025
    rtf: 18.67181990114917
8:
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
    synapse: *id004
    task: *id005
  choices: *id006
  timing:
    build_s: 1.1854464810021454
    run_s: 61.496491486992454
    rtf: 16.261090280435216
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
    sensor: *id010
    synapse: *id004
    task: *id005
  choices: *id006
  timing:
    build_s: 1.623645650994149
    run_s: 76.04717714099388
    rtf: 13.149732016297834
10:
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
    synapse: *id004
    task: *id005
  choices: *id006
  timing:
    build_s: 1.4283472489914857
    run_s: 94.80539467500057
    rtf: 10.547922968182021
11:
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
    synapse: *id004
    task: *id005
  choices: *id006
  timing:
    build_s: 1.9668003310071072
    run_s: 113.83235598300234
    rtf: 8.784848484988942
12:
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
    sensor: *id007
    synapse: *id004
    task: *id005
  choices: *id006
  timing:
    build_s: 2.236829728994053
    run_s: 34.04124697200314
    rtf: 29.376127167798508
13:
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
    synapse: *id004
    task: *id005
  choices: *id006
  timing:
    build_s: 1.695663026010152
    run_s: 71.61570764600765
    rtf: 13.963417145061847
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
    sensor: *id009
    synapse: *id004
    task: *id005
  choices: *id006
  timing:
    build_s: 1.5227898699959042
    run_s: 78.63864289699995
    rtf: 12.716394423410755
15:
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
    synapse: *id004
    task: *id005
  choices: *id006
  timing:
    build_s: 1.3516687110095518
    run_s: 75.3600977469905
    rtf: 13.269621854225035
16:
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
    synapse: *id004
    task: *id005
  choices: *id006
  timing:
    build_s: 1.5609725050017005
    run_s: 83.00383955299912
    rtf: 12.047635451387594
17:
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
    synapse: *id004
    task: *id005
  choices: *id006
  timing:
    build_s: 1.0153162209899165
    run_s: 115.23143717399216
    rtf: 8.67818734647962
18:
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
    sensor: *id007
    synapse: *id004
    task: *id005
  choices: *id006
  timing:
    build_s: 1.2169361609994667
    run_s: 38.023174930000096
    rtf: 26.299750135042114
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
    sensor: *id008
    synapse: *id004
    task: *id005
  choices: *id006
  timing:
    build_s: 1.3671776130067883
    run_s: 70.47714618500322
    rtf: 14.188996775990189
20:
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
    synapse: *id004
    task: *id005
  choices: *id006
  timing:
    build_s: 1.4867795299942372
    run_s: 68.56802931899438
    rtf: 14.58405630046283
21:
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
    synapse: *id004
    task: *id005
  choices: *id006
  timing:
    build_s: 1.4110907790018246
    run_s: 71.28735537400644
    rtf: 14.027733175870216
22:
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
    synapse: *id004
    task: *id005
  choices: *id006
  timing:
    build_s: 1.434577886990155
    run_s: 88.61182503699092
    rtf: 11.285175534783884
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
    synapse: *id004
    task: *id005
  choices: *id006
  timing:
    build_s: 1.54990899200493
    run_s: 135.51918015199772
    rtf: 7.379029292225679
