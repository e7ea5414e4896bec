# Left/right populations; r = (a_L - a_R)/(a_L + a_R), the paper's formula, cut at
# ratio_boundaries into 5 commands. The paper's boundaries (+-2.5, +-10) fit the difference
# a_L - a_R (Hz) instead, and at the lane network's rates they make most steps a full turn:
# with both populations balanced, 71-88% of control steps at 20-150 Hz per neuron; the ratio
# makes none and steers in graded steps (results/lane_decoder/steering_commands). It
# calibrates as well (the random policy stays 10.6 s on the lane, the paper's ~10 s) and,
# with the lane preset's reward baseline and clip, keeps laps on more seeds
# (conf/synapse/spore_lane_following.yaml; docs/research-notes.md, note 11).
# The paper's boundaries on the difference:  decoder.mode=difference
defaults:
  - /schema/decoder/steering@_here_
  - _self_

tau_ms: 100.0
mode: ratio
ratio_boundaries: [-0.5, -0.1, 0.1, 0.5]
boundaries: [-10.0, -2.5, 2.5, 10.0]
commands_deg: [-30.0, -15.0, 0.0, 15.0, 30.0]
