# @package _global_
# The paper's lane-following task (Sec. 3.1.2):  spore-kit task=lane_following synapse.cp=0.25
# The constant-learning-rate control of the paper:  ... synapse.anneal=false
# The paper's settings as stated (the decoder's difference, no reward baseline, the module's clip):
#   ... decoder.mode=difference synapse.baseline_tau=0 synapse.max_param_change=40
defaults:
  - /schema/task/lane_following@task
  - override /sensor: dvs
  - override /encoder: pooled
  - override /decoder: steering
  - override /network: feedforward
  - override /synapse: spore_lane_following   # SPORE for this task (its reasons there); synapse=<rule> replaces it
  - _self_

# Calibration (docs/research-notes.md, note 1), learning off. The paper measures how long the
# car "remains on the right lane until triggering a reset": reset_on=right_lane. From the first
# straight's beginning, driving straight and restarting earned as much reward per step as
# following the lane (0.865 against 0.859), from the first U-turn's beginning a quarter of it
# (0.221 against 0.854): start_s=6. The paper gives no speed; from there the frozen random
# weights stay on the right lane 4.0 s at 0.7 m/s, 9.8 s at 0.5 m/s (paper ~10 s), 14.8 s at
# 0.35 m/s (4 seeds x 1000 s; the decoder's difference mode, 10.6 s at 0.5 m/s in its ratio
# mode, the preset's): 0.5 is kept. The hand-wired map (policy=ideal) never leaves the
# right lane. The log DVS gives ~35 000 events/s at 0.5 m/s.
task:
  vehicle: bicycle       # or racecar: pybullet's racecar with physics
  speed_mps: 0.5         # m/s, calibrated (above)
  width: 128
  height: 32
  renderer: homography   # the flat ground warped (~10x cheaper); tiny: pybullet's TinyRenderer
  reset_on: right_lane   # or road: leaving the road restarts (task v0-v1)
  start: fixed           # or random: each episode starts at a uniformly drawn arc length
  start_s: 6.0           # m along the centre line: the first U-turn's beginning (above)
network:
  synapses_per_pair: 1   # 64 x 8 = 512 synapses
  exploration:
    enabled: false
