"""The contract of an encoder: events of one control interval -> spike counts (steps, neurons).

Config side: an encoder's schema (`@register("encoder", name)`) subclasses `EncoderConfig`,
which declares what it reads (`reads`, the sensor's `gives`), what it asks of the task's frame
(`check_frame`) and `build(frame_shape)`. Built side: `Encoder`.

An encoder is a map from pixels to the input neurons their events drive, the same number k
for every pixel (`neurons_of_pixel`, (height*width, k)); every event, ON or OFF, is one spike
of each of its pixel's neurons at the network step its time stamp falls into. A new encoder
builds its map in `__init__`; the counting is shared and compiled (`binning.pyx`). An encoder
that draws its spikes (`population`) overrides `encode` and uses the generator that the loop
gives at `reset` (its own stream, spawned from the run's seed, kept in checkpoints).
"""

from __future__ import annotations

import abc
from collections.abc import Iterator
from typing import ClassVar

import numpy as np

from spore_kit.encoders.binning import bin_events
from spore_kit.errors import Violation
from spore_kit.registry import contract
from spore_kit.sensors.base import Events, Gives

__all__ = ["EncoderConfig", "Encoder"]


@contract("encoder")
class EncoderConfig(abc.ABC):
    """An encoder's configuration (see the module docstring): what others ask of it, declared."""

    reads: ClassVar[Gives] = "events"  # what it encodes: the sensor's `gives`

    def check_frame(self, frame_shape: tuple[int, int]) -> Iterator[Violation]:
        """Violations of the task's frame (height, width) for this encoder (checked before anything runs)."""
        return iter(())

    @abc.abstractmethod
    def build(self, frame_shape: tuple[int, int]) -> "Encoder":
        """The encoder of a task's frames of `frame_shape`."""


class Encoder:
    """Subclasses set `shape` (height, width), `n_neurons` and `neurons_of_pixel` (int32)."""

    shape: tuple[int, int]
    n_neurons: int
    neurons_of_pixel: np.ndarray
    rng: np.random.Generator | None = None
    pixel_neurons: np.ndarray | None = None  # the input neurons of single pixels, which the exploration circuit sees

    def reset(self, rng: np.random.Generator) -> None:
        """Keep the encoder's own generator (deterministic encoders never draw from it)."""
        self.rng = rng

    def regions(self) -> np.ndarray:
        """(n_neurons, height, width) bool: the pixels whose events each neuron fires for."""
        h, w = self.shape
        out = np.zeros((self.n_neurons, h * w), bool)
        out[self.neurons_of_pixel, np.arange(h * w)[:, None]] = True
        return out.reshape(self.n_neurons, h, w)

    def encode(self, events: Events, t0_s: float, dt_s: float, counts: np.ndarray) -> None:
        """Overwrite `counts` (steps, n_neurons, int32) with the spikes of `events` in the
        interval [t0_s, t0_s + steps*dt_s); an event stamped exactly at its end (a frame
        time) goes to the last step."""
        as_array = np.ascontiguousarray
        bin_events(counts, as_array(events.x, np.int64), as_array(events.y, np.int64), as_array(events.t_s, np.float64),
                   t0_s, dt_s, self.neurons_of_pixel, self.shape[1])  # fmt: skip
