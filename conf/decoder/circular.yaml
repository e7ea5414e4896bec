# Motor neurons on a circle; v = gain * sum_k a_k (cos 2k pi/N, sin 2k pi/N).
defaults:
  - /schema/decoder/circular@_here_
  - _self_

tau_ms: 100.0
gain: 0.05   # m/s per Hz: 8 neurons at ~40 Hz with a 20 Hz imbalance give ~1 m/s
