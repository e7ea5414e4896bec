"""Decoders: turn motor spikes into actions."""
