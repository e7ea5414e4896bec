"""Policies: where the plastic synapses start and whether they learn (learn, random, ideal, file),
or a deep-RL agent in the network's place (ppo)."""
