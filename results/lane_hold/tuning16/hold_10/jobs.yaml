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
      reset_hold_s: 10.0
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
    build_s: 0.8751265790051548
    run_s: 121.94546201400226
    rtf: 147.60696874421754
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
    synapse: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id004
    task: *id005
  choices: *id006
  task: *id007
  timing:
    build_s: 0.9874213559960481
    run_s: 130.15237207899918
    rtf: 138.2994386692734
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
    synapse: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id004
    task: *id005
  choices: *id006
  task: *id007
  timing:
    build_s: 0.5809067030058941
    run_s: 132.8437041159923
    rtf: 135.49757679357785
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
    synapse: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id004
    task: *id005
  choices: *id006
  task: *id007
  timing:
    build_s: 0.425308400997892
    run_s: 123.27134074599599
    rtf: 146.01934148740622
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
    synapse: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id004
    task: *id005
  choices: *id006
  task: *id007
  timing:
    build_s: 0.6600045090017375
    run_s: 122.40196819999255
    rtf: 147.05645885195085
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
    synapse: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id004
    task: *id005
  choices: *id006
  task: *id007
  timing:
    build_s: 0.7211740600032499
    run_s: 120.55532119600684
    rtf: 149.3090460165952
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
    synapse: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id004
    task: *id005
  choices: *id006
  task: *id007
  timing:
    build_s: 0.5362778370035812
    run_s: 122.23069678299362
    rtf: 147.26251648517479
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
    synapse: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id004
    task: *id005
  choices: *id006
  task: *id007
  timing:
    build_s: 0.5333197619911516
    run_s: 120.8428147300001
    rtf: 148.95382932131727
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
    synapse: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id004
    task: *id005
  choices: *id006
  task: *id007
  timing:
    build_s: 0.48604661200079136
    run_s: 115.3122247029969
    rtf: 156.09793364373613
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
    synapse: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id004
    task: *id005
  choices: *id006
  task: *id007
  timing:
    build_s: 0.4408423010027036
    run_s: 109.81693447599537
    rtf: 163.90914648901057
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
    synapse: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id004
    task: *id005
  choices: *id006
  task: *id007
  timing:
    build_s: 0.3727337760064984
    run_s: 102.02168421899842
    rtf: 176.43308025930483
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
    synapse: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id004
    task: *id005
  choices: *id006
  task: *id007
  timing:
    build_s: 0.3972571619960945
    run_s: 98.98023622999608
    rtf: 181.85448616402755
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
    synapse: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id004
    task: *id005
  choices: *id006
  task: *id007
  timing:
    build_s: 0.49298890901263803
    run_s: 109.61205732099188
    rtf: 164.2155109568663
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
    synapse: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id004
    task: *id005
  choices: *id006
  task: *id007
  timing:
    build_s: 0.4881843180046417
    run_s: 108.57974880000984
    rtf: 165.77676959958458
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
    synapse: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id004
    task: *id005
  choices: *id006
  task: *id007
  timing:
    build_s: 0.4197048890055157
    run_s: 103.44079891699948
    rtf: 174.01257713064584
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
    synapse: *id003
    encoder:
      window: 8
      _schema_: pooled
    sensor: *id004
    task: *id005
  choices: *id006
  task: *id007
  timing:
    build_s: 0.4078597030020319
    run_s: 109.02779746700253
    rtf: 165.09551158682936
