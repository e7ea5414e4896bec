"""Pattern matching (the SPORE NEST module's `pattern_matching_showcase`): an open-loop task
whose right answer is known, on the same network code as the robot tasks; no pybullet.

## Input
`n_inputs` input neurons (a 1 x n_inputs frame of rates in Hz for `sensor=poisson`). Phases
alternate: a pattern (one of `n_patterns` fixed rate vectors, drawn once per run as
clip(max_rate*Gamma(0.2, 0.8), background, max_rate)), then background (every input at
`background_rate_hz`); each phase lasts U(phase_min_s, phase_max_s); patterns are uniform.

## Action
Spike counts of the readout groups in the control interval (`decoder=groups`: motor neuron i
in group i mod n_patterns). Group rates are counts over the last `window_s` (0.5 s) divided
by `window_s`, the window cleared when a phase starts (the showcase's readout).

## Reward
During pattern k: sigmoid(reward_scale*(carry - reward_threshold_hz)) if group k has the
highest rate, with carry = its rate minus the second highest (Hz); 0 otherwise and during
background. The showcase normalises it by its running mean (top-level `reward_norm_tau`).

## Version history
- v0: first version.
"""

from __future__ import annotations

import collections
import dataclasses
import math
from collections.abc import Iterator
from typing import ClassVar

import numpy as np

from spore_kit.errors import Violation
from spore_kit.registry import register
from spore_kit.schema import Schema, nonnegative, positive
from spore_kit.tasks.base import StepResult, Task, TaskConfig

__all__ = ["GroupWindow", "PatternMatching", "PatternMatchingTask", "pattern_reward"]


@register("task", "pattern_matching")
@dataclasses.dataclass(frozen=True)
class PatternMatching(Schema, TaskConfig):
    """Configuration of the pattern-matching task (rates in Hz, times in s)."""

    performance: ClassVar[str] = "reward_mean"  # the raw task reward, mean per bin
    action: ClassVar[str] = "group_counts"  # what step() takes (decoders/base.py)
    hand_wired: ClassVar[bool] = False  # the patterns are drawn at reset: no map before the run

    n_inputs: int = 50  # input neurons (a 1 x n_inputs frame of rates)
    n_patterns: int = 2  # rate patterns, one readout group each
    background_rate_hz: float = 2.0  # Hz, every input between patterns
    max_rate_hz: float = 60.0  # Hz, a pattern's largest rate
    gamma_shape: float = 0.2  # pattern rates: max_rate*Gamma(shape, scale), clipped
    gamma_scale: float = 0.8  # pattern rates: max_rate*Gamma(shape, scale), clipped
    phase_min_s: float = 0.5  # s, shortest phase (pattern or background)
    phase_max_s: float = 1.0  # s, longest phase
    window_s: float = 0.5  # s, window of the group rates the reward reads
    reward_scale: float = 0.2  # 1/Hz
    reward_threshold_hz: float = 25.0  # Hz, carry at which the reward is one half

    def check(self) -> Iterator[Violation]:
        yield from positive(self, "n_inputs", "n_patterns", "max_rate_hz", "gamma_shape", "gamma_scale",
                            "phase_min_s", "window_s")  # fmt: skip
        yield from nonnegative(self, "background_rate_hz", "reward_scale")
        if self.phase_max_s < self.phase_min_s:
            yield Violation("phase_max_s", self.phase_max_s, f"must be >= phase_min_s={self.phase_min_s}")
        if self.background_rate_hz > self.max_rate_hz:
            yield Violation("background_rate_hz", self.background_rate_hz, f"must be <= max_rate_hz={self.max_rate_hz}")

    @property
    def frame_shape(self) -> tuple[int, int]:
        return (1, self.n_inputs)

    @property
    def n_classes(self) -> int:
        """Readout groups the reward tells apart (decoder=groups needs as many)."""
        return self.n_patterns

    def build(self) -> "PatternMatchingTask":
        return PatternMatchingTask(self)


def pattern_reward(rates: np.ndarray, target: int | None, scale: float, threshold_hz: float) -> float:
    """The showcase's reward for group rates `rates` (Hz) when group `target` should lead."""
    if target is None or int(np.argmax(rates)) != target:
        return 0.0
    carry = float(rates[target] - np.sort(rates)[-2]) if rates.size > 1 else float(rates[target])
    return 1.0 / (1.0 + math.exp(-scale * (carry - threshold_hz))) if carry > 0 else 0.0


class GroupWindow:
    """Each readout group's rate over the last `window_s` (Hz): the group counts of the
    control intervals in the window, summed, divided by `window_s` (the showcase's readout)."""

    def __init__(self, n_groups: int, window_s: float):
        self.n_groups, self.window_s = n_groups, window_s
        self.counts: collections.deque = collections.deque()

    def add(self, counts: np.ndarray, duration_s: float) -> None:
        self.counts.append(np.asarray(counts, float).reshape(self.n_groups))
        while len(self.counts) * duration_s > self.window_s + 1e-9:
            self.counts.popleft()

    def clear(self) -> None:
        self.counts.clear()

    def rates(self) -> np.ndarray:
        if not self.counts:
            return np.zeros(self.n_groups)
        return np.sum(self.counts, axis=0) / self.window_s


class PatternMatchingTask(Task):
    """Phases of patterns and background; reward from the readout groups' rates."""

    count_names = ("patterns",)  # pattern phases begun in the bin

    def __init__(self, cfg: PatternMatching):
        self.cfg = cfg
        self.frame_shape = cfg.frame_shape
        self.patterns = np.zeros((cfg.n_patterns, cfg.n_inputs))
        self.rng: np.random.Generator | None = None  # set, and the patterns drawn, at reset

    def _duration(self) -> float:
        return float(self.rng.uniform(self.cfg.phase_min_s, self.cfg.phase_max_s))

    def _rates(self) -> np.ndarray:
        if self.target is None:
            return np.full((1, self.cfg.n_inputs), self.cfg.background_rate_hz)
        return self.patterns[self.target][None, :].copy()

    def reset(self, rng: np.random.Generator) -> np.ndarray:
        cfg = self.cfg
        self.rng = rng
        draw = cfg.max_rate_hz * rng.gamma(cfg.gamma_shape, cfg.gamma_scale, (cfg.n_patterns, cfg.n_inputs))
        self.patterns = np.clip(draw, cfg.background_rate_hz, cfg.max_rate_hz)
        self.t_s, self.target, self.next_switch_s = 0.0, None, self._duration()  # background first
        self.window = GroupWindow(cfg.n_patterns, cfg.window_s)
        self.pattern_intervals = self.correct_intervals = 0
        return self._rates()

    def group_rates(self) -> np.ndarray:
        """Each group's rate over the window (Hz): its spikes in the window / window_s."""
        return self.window.rates()

    def step(self, action: np.ndarray, duration_s: float) -> StepResult:
        cfg = self.cfg
        self.window.add(action, duration_s)
        began = 0
        if self.t_s >= self.next_switch_s - 1e-9:  # a phase starts at this control step
            self.window.clear()
            if self.target is None:
                self.target, began = int(self.rng.integers(cfg.n_patterns)), 1
            else:
                self.target = None
            self.next_switch_s += self._duration()
        rates = self.group_rates()
        reward = pattern_reward(rates, self.target, cfg.reward_scale, cfg.reward_threshold_hz)
        if self.target is not None:
            self.pattern_intervals += 1
            self.correct_intervals += int(reward > 0)
        self.t_s += duration_s
        info = {"target": -1.0 if self.target is None else float(self.target), **{f"rate_{g}_hz": float(r) for g, r in enumerate(rates)}}
        return StepResult(self._rates(), reward, {"patterns": began}, info)

    def desired_action(self, region: np.ndarray) -> np.ndarray:
        """The groups an input (pixels `region` of the 1 x n_inputs frame) should drive: each
        group by how much its pattern's rate there exceeds every other pattern's, as a share
        of the rate range (a hand-wired discriminator). Needs the patterns, drawn at reset."""
        if self.rng is None:
            raise RuntimeError("the patterns are drawn at reset: no hand-wired map before it (policy=ideal "
                               "is not available for task=pattern_matching)")
        rates = self.patterns[:, np.nonzero(region.reshape(-1))[0]].mean(axis=1)
        span = max(self.cfg.max_rate_hz - self.cfg.background_rate_hz, 1e-12)
        lead = np.array([rates[g] - np.max(np.delete(rates, g), initial=self.cfg.background_rate_hz) for g in range(rates.size)])
        return np.clip(lead / span, 0.0, 1.0)

    def bin_metrics(self) -> dict[str, float]:
        """correct_fraction: the share of pattern-phase control steps in which the target group
        led with a positive carry."""
        value = self.correct_intervals / self.pattern_intervals if self.pattern_intervals else 0.0
        self.pattern_intervals = self.correct_intervals = 0
        return {"correct_fraction": value}

    def state(self) -> dict:
        return {"rng": self.rng, "patterns": self.patterns.copy(), "t_s": self.t_s, "target": self.target,
                "next_switch_s": self.next_switch_s, "window": [w.copy() for w in self.window.counts],
                "pattern_intervals": self.pattern_intervals, "correct_intervals": self.correct_intervals}  # fmt: skip

    def restore(self, state: dict) -> None:
        self.rng, self.patterns, self.t_s, self.target = state["rng"], state["patterns"].copy(), state["t_s"], state["target"]
        self.next_switch_s = state["next_switch_s"]
        self.window.counts = collections.deque(w.copy() for w in state["window"])
        self.pattern_intervals, self.correct_intervals = state["pattern_intervals"], state["correct_intervals"]

    def close(self) -> None:
        """Nothing to release: no simulator."""
