"""Sensors: turn rendered frames into what the agent perceives (address events)."""
