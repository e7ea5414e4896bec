# Full left or full right, by the motor halves' spike counts.
defaults:
  - /schema/decoder/bang_bang@_here_
  - _self_
angle_deg: 30.0
