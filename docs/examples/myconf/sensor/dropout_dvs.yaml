# The event camera that loses events; DVS keys as in conf/sensor/dvs.yaml.
defaults:
  - /schema/sensor/dropout_dvs@_here_
  - _self_
keep: 0.5
