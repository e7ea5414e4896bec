hydra:
  run:
    dir: outputs/${now:%Y-%m-%d}/${now:%H-%M-%S}
  sweep:
    dir: /work/runs/s66/hold16
    subdir: ${hydra.job.num}
  launcher:
    _target_: hydra_plugins.hydra_joblib_launcher.joblib_launcher.JoblibLauncher
    n_jobs: 2
    backend: null
    prefer: processes
    require: null
    verbose: 0
    timeout: null
    pre_dispatch: 2*n_jobs
    batch_size: auto
    temp_folder: null
    max_nbytes: null
    mmap_mode: r
  sweeper:
    _target_: hydra._internal.core_plugins.basic_sweeper.BasicSweeper
    max_batch_size: null
    params:
      synapse.anneal: true,false
      seed: range(12)
  help:
    app_name: ${hydra.job.name}
    header: '${hydra.help.app_name} is powered by Hydra.

      '
    footer: 'Powered by Hydra (https://hydra.cc)

      Use --hydra-help to view Hydra specific help

      '
    template: '${hydra.help.header}

      == Configuration groups ==

      Compose your configuration from those groups (group=option)


      $APP_CONFIG_GROUPS


      == Config ==

      Override anything in the config (foo.bar=value)


      $CONFIG


      ${hydra.help.footer}

      '
  hydra_help:
    template: 'Hydra (${hydra.runtime.version})

      See https://hydra.cc for more info.


      == Flags ==

      $FLAGS_HELP


      == Configuration groups ==

      Compose your configuration from those groups (For example, append hydra/job_logging=disabled
      to command line)


      $HYDRA_CONFIG_GROUPS


      Use ''--cfg hydra'' to Show the Hydra config.

      '
    hydra_help: ???
  hydra_logging:
    version: 1
    formatters:
      simple:
        format: '[%(asctime)s][HYDRA] %(message)s'
    handlers:
      console:
        class: logging.StreamHandler
        formatter: simple
        stream: ext://sys.stdout
    root:
      level: INFO
      handlers:
      - console
    loggers:
      logging_example:
        level: DEBUG
    disable_existing_loggers: false
  job_logging:
    version: 1
    formatters:
      simple:
        format: '[%(asctime)s][%(name)s][%(levelname)s] - %(message)s'
    handlers:
      console:
        class: logging.StreamHandler
        formatter: simple
        stream: ext://sys.stdout
      file:
        class: logging.FileHandler
        formatter: simple
        filename: ${hydra.runtime.output_dir}/${hydra.job.name}.log
    root:
      level: INFO
      handlers:
      - console
      - file
    disable_existing_loggers: false
  env: {}
  mode: MULTIRUN
  searchpath: []
  callbacks:
    collect:
      _target_: spore_kit.cli.callbacks.CollectSweep
      snapshots:
      - 0
      - 3600
      - 14400
      - 18000
  output_subdir: .hydra
  overrides:
    hydra:
    - hydra/launcher=joblib
    - hydra.launcher.n_jobs=2
    - hydra.sweep.dir=/work/runs/s66/hold16
    - hydra.mode=MULTIRUN
    task:
    - +experiment=kaiser2019/lane_annealing
    - progress=false
    - seed=range(100,116)
    - synapse.anneal=true
    - task.reset_hold_s=10
  job:
    name: main
    chdir: false
    override_dirname: +experiment=kaiser2019/lane_annealing,progress=false,seed=range(100,116),synapse.anneal=true,task.reset_hold_s=10
    id: ???
    num: ???
    config_name: config
    env_set: {}
    env_copy: []
    config:
      override_dirname:
        kv_sep: '='
        item_sep: ','
        exclude_keys: []
  runtime:
    version: 1.3.8
    version_base: '1.3'
    cwd: /work/runs/s66
    config_sources:
    - path: hydra.conf
      schema: pkg
      provider: hydra
    - path: spore_kit_conf
      schema: pkg
      provider: main
    - path: ''
      schema: structured
      provider: schema
    output_dir: ???
    choices:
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
  verbose: false
duration: 18000.0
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
network:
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
decoder:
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
synapse:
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
sensor:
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
task:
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
