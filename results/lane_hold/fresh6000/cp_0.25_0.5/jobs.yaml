0:
  config:
    duration: 18000.0
    seed: 6000
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: false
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
      T_lambda: 0.0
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
      start: fixed
      start_s: 6.0
      reset_hold_s: 0.0
      _schema_: lane_following
  choices: &id005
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
  task: &id006
    performance: time_on_lane_s
    per_episode:
      time_on_lane_s: resets
      distance_on_lane_m: resets
    criterion:
    - 60.0
    - 0.0
  timing:
    build_s: 0.7366518669950892
    run_s: 135.47054372400453
    rtf: 132.8702130012232
1:
  config:
    duration: 18000.0
    seed: 6000
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: false
    device: standalone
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
      cp: 0.5
      simulate_retracted: false
      delete_retracted: false
      anneal: true
      anneal_lambda: 8.5e-05
      anneal_interval: 600.0
      baseline_tau: 25.0
      T_lambda: 0.0
      _schema_: spore
    task: *id004
  choices: *id005
  task: *id006
  timing:
    build_s: 0.7521097229982843
    run_s: 132.76155806099996
    rtf: 135.58141575688302
2:
  config:
    duration: 18000.0
    seed: 6001
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: false
    device: standalone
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
    synapse: *id007
    task: *id004
  choices: *id005
  task: *id006
  timing:
    build_s: 0.6467068950005341
    run_s: 134.39602492700214
    rtf: 133.93253267555187
3:
  config:
    duration: 18000.0
    seed: 6001
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: false
    device: standalone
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
    synapse: *id008
    task: *id004
  choices: *id005
  task: *id006
  timing:
    build_s: 0.5755538160010474
    run_s: 127.48709477100056
    rtf: 141.19076156165144
4:
  config:
    duration: 18000.0
    seed: 6002
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: false
    device: standalone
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
    synapse: *id007
    task: *id004
  choices: *id005
  task: *id006
  timing:
    build_s: 0.5259477010040428
    run_s: 130.23823681299837
    rtf: 138.2082592675542
5:
  config:
    duration: 18000.0
    seed: 6002
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: false
    device: standalone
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
    synapse: *id008
    task: *id004
  choices: *id005
  task: *id006
  timing:
    build_s: 0.5150081860047067
    run_s: 132.99827638200077
    rtf: 135.34009980926353
6:
  config:
    duration: 18000.0
    seed: 6003
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: false
    device: standalone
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
    synapse: *id007
    task: *id004
  choices: *id005
  task: *id006
  timing:
    build_s: 0.648990223002329
    run_s: 127.71813307900447
    rtf: 140.9353516690185
7:
  config:
    duration: 18000.0
    seed: 6003
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: false
    device: standalone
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
    synapse: *id008
    task: *id004
  choices: *id005
  task: *id006
  timing:
    build_s: 0.5681856109949877
    run_s: 118.43962291200296
    rtf: 151.97616775066442
8:
  config:
    duration: 18000.0
    seed: 6004
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: false
    device: standalone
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
    synapse: *id007
    task: *id004
  choices: *id005
  task: *id006
  timing:
    build_s: 0.5659586080000736
    run_s: 140.4681234669988
    rtf: 128.1429519789155
9:
  config:
    duration: 18000.0
    seed: 6004
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: false
    device: standalone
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
    synapse: *id008
    task: *id004
  choices: *id005
  task: *id006
  timing:
    build_s: 0.543737535001128
    run_s: 146.02664372499567
    rtf: 123.26517641464429
10:
  config:
    duration: 18000.0
    seed: 6005
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: false
    device: standalone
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
    synapse: *id007
    task: *id004
  choices: *id005
  task: *id006
  timing:
    build_s: 0.4782617909950204
    run_s: 225.98887781799567
    rtf: 79.64993752699915
11:
  config:
    duration: 18000.0
    seed: 6005
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: false
    device: standalone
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
    synapse: *id008
    task: *id004
  choices: *id005
  task: *id006
  timing:
    build_s: 0.7032824310008436
    run_s: 223.89940898500208
    rtf: 80.3932448129228
12:
  config:
    duration: 18000.0
    seed: 6006
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: false
    device: standalone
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
    synapse: *id007
    task: *id004
  choices: *id005
  task: *id006
  timing:
    build_s: 0.4267485700038378
    run_s: 155.09526644600555
    rtf: 116.0577006150376
13:
  config:
    duration: 18000.0
    seed: 6006
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: false
    device: standalone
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
    synapse: *id008
    task: *id004
  choices: *id005
  task: *id006
  timing:
    build_s: 0.5925206760002766
    run_s: 136.14402406700538
    rtf: 132.21292762098042
14:
  config:
    duration: 18000.0
    seed: 6007
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: false
    device: standalone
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
    synapse: *id007
    task: *id004
  choices: *id005
  task: *id006
  timing:
    build_s: 0.5281293570005801
    run_s: 128.18812130999868
    rtf: 140.41862706194445
15:
  config:
    duration: 18000.0
    seed: 6007
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: false
    device: standalone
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
    synapse: *id008
    task: *id004
  choices: *id005
  task: *id006
  timing:
    build_s: 0.5227504200011026
    run_s: 117.44587737899565
    rtf: 153.26208464443872
16:
  config:
    duration: 18000.0
    seed: 6008
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: false
    device: standalone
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
    synapse: *id007
    task: *id004
  choices: *id005
  task: *id006
  timing:
    build_s: 0.45934559799934505
    run_s: 128.58211551200657
    rtf: 139.98836407633394
17:
  config:
    duration: 18000.0
    seed: 6008
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: false
    device: standalone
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
    synapse: *id008
    task: *id004
  choices: *id005
  task: *id006
  timing:
    build_s: 0.4119437370027299
    run_s: 123.47776825899928
    rtf: 145.77522945057058
18:
  config:
    duration: 18000.0
    seed: 6009
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: false
    device: standalone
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
    synapse: *id007
    task: *id004
  choices: *id005
  task: *id006
  timing:
    build_s: 0.4969012770015979
    run_s: 128.36762943299982
    rtf: 140.222266933697
19:
  config:
    duration: 18000.0
    seed: 6009
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: false
    device: standalone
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
    synapse: *id008
    task: *id004
  choices: *id005
  task: *id006
  timing:
    build_s: 0.4185421950023738
    run_s: 130.1728675100021
    rtf: 138.27766372755775
20:
  config:
    duration: 18000.0
    seed: 6010
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: false
    device: standalone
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
    synapse: *id007
    task: *id004
  choices: *id005
  task: *id006
  timing:
    build_s: 0.6171803140023258
    run_s: 143.7976621889975
    rtf: 125.17588760477949
21:
  config:
    duration: 18000.0
    seed: 6010
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: false
    device: standalone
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
    synapse: *id008
    task: *id004
  choices: *id005
  task: *id006
  timing:
    build_s: 0.41407370600063587
    run_s: 152.6146046520007
    rtf: 117.94415115803943
22:
  config:
    duration: 18000.0
    seed: 6011
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: false
    device: standalone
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
    synapse: *id007
    task: *id004
  choices: *id005
  task: *id006
  timing:
    build_s: 0.6600723910014494
    run_s: 134.98204360400268
    rtf: 133.35107040464334
23:
  config:
    duration: 18000.0
    seed: 6011
    dt: 1.0
    control_dt: 10.0
    reward_tau: 1.0
    reward_norm_tau: 0.0
    metrics_bin: 250.0
    snapshot_every: 3600.0
    progress: false
    device: standalone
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
    synapse: *id008
    task: *id004
  choices: *id005
  task: *id006
  timing:
    build_s: 0.49527825999393826
    run_s: 131.3998534420025
    rtf: 136.986454158755
