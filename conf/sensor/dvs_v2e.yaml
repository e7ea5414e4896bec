# The log DVS with v2e's default noise (Hu et al. 2021; v2e's EventEmulator defaults): threshold
# mismatch of s.d. 0.03 and leak events at 0.1 Hz per pixel; no shot noise, no refractory period
# and no low-pass, as v2e's defaults.
defaults:
  - /schema/sensor/dvs@_here_
  - _self_

model: log
contrast_threshold: 0.2
noise:
  threshold_sigma: 0.03
  leak_rate_hz: 0.1
