# Poisson spikes at the rates (Hz) the task's frame holds (task=pattern_matching).
defaults:
  - /schema/sensor/poisson@_here_
  - _self_
