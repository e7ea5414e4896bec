# Left/right populations; r = a_L - a_R (Hz) cut at the paper's boundaries into 5 commands.
# At the lane network's rates these boundaries make most steps a full turn: with both
# populations balanced, 71-88% of control steps at 20-150 Hz per neuron
# (results/lane_decoder/steering_commands). mode=ratio, the paper's (a_L - a_R)/(a_L + a_R),
# steers in graded steps and calibrates as well (random policy 10.6 s on the lane); alone it
# keeps laps on no more seeds, with the reward baseline and max_param_change=10 on 6 of 8
# tuning seeds and 7 of 12 fresh ones (docs/research-notes.md, note 11). The paper's
# boundaries stay the default.
defaults:
  - /schema/decoder/steering@_here_
  - _self_

tau_ms: 100.0
mode: difference
boundaries: [-10.0, -2.5, 2.5, 10.0]
commands_deg: [-30.0, -15.0, 0.0, 15.0, 30.0]
