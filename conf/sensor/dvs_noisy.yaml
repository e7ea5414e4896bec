# The log DVS with v2e's 'noisy' preset (Hu et al. 2021): threshold mismatch of s.d. 0.05, shot
# noise at 5 Hz per pixel, leak events at 0.1 Hz and a 30 Hz photoreceptor low-pass.
defaults:
  - /schema/sensor/dvs@_here_
  - _self_

model: log
contrast_threshold: 0.2
noise:
  threshold_sigma: 0.05
  shot_rate_hz: 5.0
  leak_rate_hz: 0.1
  cutoff_hz: 30.0
