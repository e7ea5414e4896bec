# A recording replayed as the network's input, open loop (whatever the task renders):
#   spore-kit task=reaching sensor=recorded sensor.path=outputs/<run>/events
# path: a run's events/ (sensor.record=true), a tonic .npy with <name>.json beside it holding
# {"sensor_size": [width, height, 2]}, or an .aedat4 file (pip install "spore-kit[events]").
defaults:
  - /schema/sensor/recorded@_here_
  - _self_

path: ""   # required
