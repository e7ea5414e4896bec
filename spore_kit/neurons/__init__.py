"""Neuron models and input layers, one module each."""
