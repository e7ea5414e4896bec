0:
  config:
    duration: 18000.0
    seed: 1000
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: &id001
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
    network: &id002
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
    policy:
      _schema_: learn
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
      start_s: 6.0
      _schema_: lane_following
  choices: &id006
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
  timing:
    build_s: 3.256072074000258
    run_s: 790.6658546049985
    rtf: 22.765622032574626
1:
  config:
    duration: 18000.0
    seed: 1001
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id001
    network: *id002
    policy:
      _schema_: learn
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id004
    task: *id005
  choices: *id006
  timing:
    build_s: 0.8405577679986891
    run_s: 773.7393649049991
    rtf: 23.26364770417241
2:
  config:
    duration: 18000.0
    seed: 1002
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id001
    network: *id002
    policy:
      _schema_: learn
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id004
    task: *id005
  choices: *id006
  timing:
    build_s: 0.5606949050015828
    run_s: 319.2878199780025
    rtf: 56.37546712943863
3:
  config:
    duration: 18000.0
    seed: 1003
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id001
    network: *id002
    policy:
      _schema_: learn
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id004
    task: *id005
  choices: *id006
  timing:
    build_s: 0.6526177589985309
    run_s: 321.272448513002
    rtf: 56.02721329921801
4:
  config:
    duration: 18000.0
    seed: 1004
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id001
    network: *id002
    policy:
      _schema_: learn
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id004
    task: *id005
  choices: *id006
  timing:
    build_s: 0.6184753730012744
    run_s: 302.3794932000019
    rtf: 59.527846314942785
5:
  config:
    duration: 18000.0
    seed: 1005
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id001
    network: *id002
    policy:
      _schema_: learn
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id004
    task: *id005
  choices: *id006
  timing:
    build_s: 0.9860818509987439
    run_s: 367.36183661700125
    rtf: 48.998012874065026
6:
  config:
    duration: 18000.0
    seed: 1006
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id001
    network: *id002
    policy:
      _schema_: learn
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id004
    task: *id005
  choices: *id006
  timing:
    build_s: 0.6076294670019706
    run_s: 343.2171657030012
    rtf: 52.44492932960142
7:
  config:
    duration: 18000.0
    seed: 1007
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id001
    network: *id002
    policy:
      _schema_: learn
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id004
    task: *id005
  choices: *id006
  timing:
    build_s: 0.6386989800012088
    run_s: 763.6745692609984
    rtf: 23.570249324157086
8:
  config:
    duration: 18000.0
    seed: 1008
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id001
    network: *id002
    policy:
      _schema_: learn
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id004
    task: *id005
  choices: *id006
  timing:
    build_s: 10.925594041000295
    run_s: 340.4337058730016
    rtf: 52.8737304487555
9:
  config:
    duration: 18000.0
    seed: 1009
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id001
    network: *id002
    policy:
      _schema_: learn
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id004
    task: *id005
  choices: *id006
  timing:
    build_s: 0.6846950520011887
    run_s: 447.1566628110013
    rtf: 40.25434818939066
10:
  config:
    duration: 18000.0
    seed: 1010
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id001
    network: *id002
    policy:
      _schema_: learn
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id004
    task: *id005
  choices: *id006
  timing:
    build_s: 1.153761214001861
    run_s: 432.89889024100194
    rtf: 41.58014817265783
11:
  config:
    duration: 18000.0
    seed: 1011
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id001
    network: *id002
    policy:
      _schema_: learn
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id004
    task: *id005
  choices: *id006
  timing:
    build_s: 0.8985523890005425
    run_s: 475.18943184100135
    rtf: 37.87963029872855
12:
  config:
    duration: 18000.0
    seed: 1000
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id001
    network: *id002
    policy:
      _schema_: learn
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: &id007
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
    task: *id005
  choices: *id006
  timing:
    build_s: 7.2778670670013526
    run_s: 778.8933166159986
    rtf: 23.10971171020352
13:
  config:
    duration: 18000.0
    seed: 1001
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id001
    network: *id002
    policy:
      _schema_: learn
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id007
    task: *id005
  choices: *id006
  timing:
    build_s: 1.1123007099995448
    run_s: 775.3380668760001
    rtf: 23.21567941649735
14:
  config:
    duration: 18000.0
    seed: 1002
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id001
    network: *id002
    policy:
      _schema_: learn
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id007
    task: *id005
  choices: *id006
  timing:
    build_s: 0.632618793999427
    run_s: 316.6289375089982
    rtf: 56.8488785062119
15:
  config:
    duration: 18000.0
    seed: 1003
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id001
    network: *id002
    policy:
      _schema_: learn
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id007
    task: *id005
  choices: *id006
  timing:
    build_s: 0.8595137369993608
    run_s: 316.4290086100009
    rtf: 56.88479725379736
16:
  config:
    duration: 18000.0
    seed: 1004
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id001
    network: *id002
    policy:
      _schema_: learn
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id007
    task: *id005
  choices: *id006
  timing:
    build_s: 0.7796765340026468
    run_s: 304.3595720109988
    rtf: 59.14057468627773
17:
  config:
    duration: 18000.0
    seed: 1005
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id001
    network: *id002
    policy:
      _schema_: learn
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id007
    task: *id005
  choices: *id006
  timing:
    build_s: 0.7698688050004421
    run_s: 361.447201682
    rtf: 49.7998045530211
18:
  config:
    duration: 18000.0
    seed: 1006
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id001
    network: *id002
    policy:
      _schema_: learn
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id007
    task: *id005
  choices: *id006
  timing:
    build_s: 0.9305257060004806
    run_s: 337.51672805199996
    rtf: 53.33069001909383
19:
  config:
    duration: 18000.0
    seed: 1007
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id001
    network: *id002
    policy:
      _schema_: learn
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id007
    task: *id005
  choices: *id006
  timing:
    build_s: 0.8349623129979591
    run_s: 573.8945761790019
    rtf: 31.364645611122956
20:
  config:
    duration: 18000.0
    seed: 1008
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id001
    network: *id002
    policy:
      _schema_: learn
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id007
    task: *id005
  choices: *id006
  timing:
    build_s: 10.494924215003266
    run_s: 345.691238206
    rtf: 52.06958699159643
21:
  config:
    duration: 18000.0
    seed: 1009
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id001
    network: *id002
    policy:
      _schema_: learn
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id007
    task: *id005
  choices: *id006
  timing:
    build_s: 0.7226441389975662
    run_s: 447.40460668000014
    rtf: 40.232039928176796
22:
  config:
    duration: 18000.0
    seed: 1010
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id001
    network: *id002
    policy:
      _schema_: learn
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id007
    task: *id005
  choices: *id006
  timing:
    build_s: 1.1151242870000715
    run_s: 423.4427380870002
    rtf: 42.50869924306444
23:
  config:
    duration: 18000.0
    seed: 1011
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id001
    network: *id002
    policy:
      _schema_: learn
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id007
    task: *id005
  choices: *id006
  timing:
    build_s: 0.7663278239997453
    run_s: 478.2326651399999
    rtf: 37.63858329236169
24:
  config:
    duration: 18000.0
    seed: 1000
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id001
    network: *id002
    policy:
      _schema_: learn
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: &id008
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
      anneal: false
      anneal_lambda: 8.5e-05
      anneal_interval: 600.0
      baseline_tau: 25.0
      _schema_: spore
    task: *id005
  choices: *id006
  timing:
    build_s: 2.528459084001952
    run_s: 1062.6214500120004
    rtf: 16.939240215597682
25:
  config:
    duration: 18000.0
    seed: 1001
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id001
    network: *id002
    policy:
      _schema_: learn
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id008
    task: *id005
  choices: *id006
  timing:
    build_s: 2.466971902002115
    run_s: 1051.0526091399988
    rtf: 17.12568889841595
26:
  config:
    duration: 18000.0
    seed: 1002
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id001
    network: *id002
    policy:
      _schema_: learn
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id008
    task: *id005
  choices: *id006
  timing:
    build_s: 0.7402773859976151
    run_s: 640.7976699430001
    rtf: 28.08998978039531
27:
  config:
    duration: 18000.0
    seed: 1003
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id001
    network: *id002
    policy:
      _schema_: learn
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id008
    task: *id005
  choices: *id006
  timing:
    build_s: 2.4796569390018703
    run_s: 634.6996470279992
    rtf: 28.35987082123893
28:
  config:
    duration: 18000.0
    seed: 1004
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id001
    network: *id002
    policy:
      _schema_: learn
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id008
    task: *id005
  choices: *id006
  timing:
    build_s: 0.6227344620019721
    run_s: 1091.7492744830015
    rtf: 16.48730200303903
29:
  config:
    duration: 18000.0
    seed: 1005
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id001
    network: *id002
    policy:
      _schema_: learn
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id008
    task: *id005
  choices: *id006
  timing:
    build_s: 0.5590964460025134
    run_s: 1093.1869000469997
    rtf: 16.46561992210675
30:
  config:
    duration: 18000.0
    seed: 1006
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id001
    network: *id002
    policy:
      _schema_: learn
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id008
    task: *id005
  choices: *id006
  timing:
    build_s: 0.6762578850029968
    run_s: 320.2378323189987
    rtf: 56.20822458624954
31:
  config:
    duration: 18000.0
    seed: 1007
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id001
    network: *id002
    policy:
      _schema_: learn
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id008
    task: *id005
  choices: *id006
  timing:
    build_s: 0.6393153659992095
    run_s: 318.81703081399974
    rtf: 56.45871537678718
32:
  config:
    duration: 18000.0
    seed: 1008
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id001
    network: *id002
    policy:
      _schema_: learn
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id008
    task: *id005
  choices: *id006
  timing:
    build_s: 0.773823043997254
    run_s: 297.9942510809997
    rtf: 60.403849855168204
33:
  config:
    duration: 18000.0
    seed: 1009
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id001
    network: *id002
    policy:
      _schema_: learn
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id008
    task: *id005
  choices: *id006
  timing:
    build_s: 0.5776603699996485
    run_s: 303.7029566230012
    rtf: 59.268438477351175
34:
  config:
    duration: 18000.0
    seed: 1010
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id001
    network: *id002
    policy:
      _schema_: learn
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id008
    task: *id005
  choices: *id006
  timing:
    build_s: 0.6160990050011605
    run_s: 305.8422116539987
    rtf: 58.85387730704589
35:
  config:
    duration: 18000.0
    seed: 1011
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 1800.0
    progress: false
    device: standalone
    target: cython
    cache_dir: null
    video: false
    video_window: 30.0
    video_starts: null
    video_fps: 25
    checkpoint_every: null
    resume: false
    decoder: *id001
    network: *id002
    policy:
      _schema_: learn
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id003
    synapse: *id008
    task: *id005
  choices: *id006
  timing:
    build_s: 0.5686727209977107
    run_s: 310.7090686849988
    rtf: 57.93200718659632
