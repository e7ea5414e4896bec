# No plasticity: SPORE's theta -> w map (Eq. 8), fixed (spore_kit/rules/static.py); what the
# frozen reference policies need without SPORE's traces, accumulators and noise
defaults:
  - /schema/synapse/static@_here_
  - _self_
