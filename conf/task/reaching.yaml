# @package _global_
# The paper's reaching task (Sec. 3.1.1):  spore-kit task=reaching synapse.cp=0.25
defaults:
  - /schema/task/reaching@task
  - override /sensor: dvs
  - override /encoder: pixel_axis
  - override /decoder: circular
  - override /network: feedforward
  - _self_

task:
  # The paper gives no values for beta_lim and v_lim. beta_lim = 45 deg rewards a heading
  # within a quarter turn of the goal direction, growing to 32x at 0 deg; v_lim = 0.1 m/s
  # (5% of the ~2 m/s the decoder reaches) keeps a jittering, nearly still ball unrewarded.
  beta_lim_deg: 45.0
  v_lim_mps: 0.1
synapse:
  tau_e: 1000.0     # episode length 1 s (reaching)
  cp: 0.25          # the paper sweeps 0, 0.25, 1
network:
  synapses_per_pair: 10
  exploration:
    enabled: true
