# Motor neurons on a circle; v = gain * sum_k a_k (cos 2k pi/N, sin 2k pi/N).
defaults:
  - /schema/decoder/circular@_here_
  - _self_

tau_ms: 100.0
gain: 1.6    # m/s per Hz (the paper gives none). With the task's 6 m/s speed limit, a strong
             # policy moves at the limit and the random policy's motor noise (~20 Hz per
             # neuron) mostly does too, so that it wanders: 0.4 left it pinned to a wall
             # (docs/research-notes.md, note 1)
