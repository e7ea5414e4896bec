# Event camera from rendered frames; model=gazebo_plugin reproduces the paper-era plugin.
defaults:
  - /schema/sensor/dvs@_here_
  - _self_

model: log
contrast_threshold: 0.2
