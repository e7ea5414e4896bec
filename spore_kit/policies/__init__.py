"""Policies: where the plastic synapses start and whether they learn (learn, random, ideal, file)."""
