# Left/right populations; r = a_L - a_R (Hz) cut at the paper's boundaries into 5 commands.
defaults:
  - /schema/decoder/steering@_here_
  - _self_

tau_ms: 100.0
mode: difference
boundaries: [-10.0, -2.5, 2.5, 10.0]
commands_deg: [-30.0, -15.0, 0.0, 15.0, 30.0]
