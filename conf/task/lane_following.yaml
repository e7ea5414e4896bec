# @package _global_
# The paper's lane-following task (Sec. 3.1.2):  spore-kit task=lane_following synapse.cp=0.25
# The constant-learning-rate control of the paper:  ... synapse.anneal=false
defaults:
  - /schema/task/lane_following@task
  - override /sensor: dvs
  - override /encoder: pooled
  - override /decoder: steering
  - override /network: feedforward
  - override /synapse: spore_lane_following   # the paper's rule settings for this task; synapse=<rule> replaces it
  - _self_

# Calibration (docs/calibration.md), learning off: the hand-wired map (policy=ideal) never
# leaves the road. The paper gives no speed; at 1 m/s the frozen random weights left the road
# every 3.9 s (4 seeds x 1000 s; paper ~10 s), at 0.5 m/s every 21 s, at 0.7 m/s every 8.8 s
# (4 seeds x 300 s): 0.7 is kept. The log DVS gives ~75 000 events/s at 1 m/s; the Gazebo
# plugin model fewer, but a worse random policy.
task:
  vehicle: bicycle       # or racecar: pybullet's racecar with physics
  speed_mps: 0.7         # m/s, calibrated (above)
  width: 128
  height: 32
  renderer: homography   # the flat ground warped (~10x cheaper); tiny: pybullet's TinyRenderer
  reset_on: road         # or right_lane: leaving the right lane restarts (the task docstring, Reset)
network:
  synapses_per_pair: 1   # 64 x 8 = 512 synapses
  exploration:
    enabled: false
