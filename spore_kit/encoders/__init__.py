"""Encoders: turn address events into input spike counts per network time step."""
