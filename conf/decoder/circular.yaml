# Motor neurons on a circle; v = gain * sum_k a_k (cos 2k pi/N, sin 2k pi/N).
defaults:
  - /schema/decoder/circular@_here_
  - _self_

tau_ms: 100.0
gain: 0.4    # m/s per Hz (the paper gives none): the initial policy then moves the ball at
             # ~2 m/s, ~35 DVS events/s; at 0.05 it crawls (~5 events/s) and rarely reaches
