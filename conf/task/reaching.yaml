# @package _global_
# The paper's reaching task (Sec. 3.1.1):  spore-kit task=reaching synapse.cp=0.25
defaults:
  - /schema/task/reaching@task
  - override /sensor: dvs
  - override /encoder: pixel_axis
  - override /decoder: circular
  - override /network: feedforward
  - override /synapse: spore_reaching   # the paper's rule settings for this task; synapse=<rule> replaces it
  - _self_

task:
  # The paper gives no values for beta_lim and v_lim. beta_lim = 45 deg rewards a heading
  # within a quarter turn of the goal direction, growing to 32x at 0 deg; v_lim = 0.1 m/s
  # keeps a jittering, nearly still ball unrewarded.
  beta_lim_deg: 45.0
  v_lim_mps: 0.1
  # Calibrated (docs/research-notes.md, note 1; the paper is silent): a reach is the ball touching the
  # 2 m goal disc (the ideal policy: ~330 reaches per 250 s; with "centre inside" it hovers
  # at 3.6-4.5 m and scores 2-6), resets land >= 6 m from the centre, speed limit 6 m/s.
  reach: overlap
  reset_min_distance_m: 6.0
  max_speed_mps: 6.0
network:
  synapses_per_pair: 10
  exploration:
    enabled: true
