"""The deep-RL anchor: PPO (stable-baselines3) in the network's place, on the same task.

`policy=ppo` trains PPO (Schulman et al. 2017) on the task as a gymnasium environment
(`spore_kit.gym_envs.TaskEnv`: the control interval's DVS event image in, the action in
[-1, 1] out, the paper's raw reward) for the run's `duration`, one env step per control
interval, and writes the same metrics table as a network's run. The defaults are
stable-baselines3's (its MlpPolicy: two hidden layers of 64 tanh units). Needs the extra
`[rl]` (stable-baselines3 and a CPU torch).
"""

from __future__ import annotations

import dataclasses
import importlib.util
from collections.abc import Callable, Iterator
from typing import ClassVar

from spore_kit.errors import Violation
from spore_kit.policies.base import Policy
from spore_kit.registry import register, registered
from spore_kit.schema import positive

__all__ = ["Ppo"]


@register("policy", "ppo")
@dataclasses.dataclass(frozen=True)
class Ppo(Policy):
    """PPO on the task's gymnasium environment; stable-baselines3's defaults."""

    agent: ClassVar[bool] = True
    learning_rate: float = 3e-4  # Adam's step size
    n_steps: int = 2048  # env steps per rollout (20.48 s of simulated time at 10 ms)
    batch_size: int = 64  # minibatch size of each gradient step
    n_epochs: int = 10  # passes over each rollout
    gamma: float = 0.99  # discount per env step (a horizon of ~1 s at 10 ms)
    gae_lambda: float = 0.95  # GAE's lambda: the bias-variance trade-off of the advantages
    clip_range: float = 0.2  # PPO's clip of the probability ratio, 1 +- clip_range
    ent_coef: float = 0.0  # weight of the entropy bonus in the loss
    hidden: list[int] = dataclasses.field(default_factory=lambda: [64, 64])  # the policy's and the value function's hidden layers
    episode_s: float = 250.0  # simulated s per episode (the tasks never end: truncated, bootstrapped)
    threads: int = 1  # torch threads: one per job, so that parallel jobs do not compete

    def check(self) -> Iterator[Violation]:
        yield from positive(self, "learning_rate", "n_epochs", "episode_s", "threads")
        for key in ("n_steps", "batch_size"):  # PPO normalises the advantages over them
            if getattr(self, key) < 2:
                yield Violation(key, getattr(self, key), "must be >= 2")
        if not 0 < self.gamma <= 1:
            yield Violation("gamma", self.gamma, "must be in (0, 1]")
        if not self.hidden or min(self.hidden) < 1:
            yield Violation("hidden", list(self.hidden), "needs one or more layer sizes >= 1")

    def check_task(self, task) -> Iterator[Violation]:
        if not task.agent_dims:  # what tasks declare an agent action (TaskConfig.agent_dims) take
            kinds = sorted({cls.action for cls in registered()["task"].values() if cls.agent_dims})
            yield Violation("policy", "ppo", f"trains on tasks of {' or '.join(kinds)} actions; the task takes {task.action}")
        for module in ("stable_baselines3", "torch"):
            if importlib.util.find_spec(module) is None:
                yield Violation("policy", "ppo", f"needs {module}: pip install 'spore-kit[rl]'")

    def train(self, env, steps: int, seed: int, on_step: Callable[[float, dict], None]) -> None:
        """Train for `steps` env steps from `seed`; `on_step(reward, info)` after each step."""
        import torch
        from stable_baselines3 import PPO
        from stable_baselines3.common.callbacks import BaseCallback
        from stable_baselines3.common.logger import Logger

        class Steps(BaseCallback):
            def _on_step(self) -> bool:
                on_step(float(self.locals["rewards"][0]), self.locals["infos"][0])
                return self.num_timesteps < steps  # stop at `steps`, not at the end of the rollout

        torch.set_num_threads(self.threads)
        torch.distributions.Distribution.set_default_validate_args(False)  # argument checks per step: 12% of the time
        model = PPO("MlpPolicy", env, learning_rate=self.learning_rate, n_steps=self.n_steps, batch_size=self.batch_size,
                    n_epochs=self.n_epochs, gamma=self.gamma, gae_lambda=self.gae_lambda, clip_range=self.clip_range,
                    ent_coef=self.ent_coef, policy_kwargs={"net_arch": list(self.hidden)}, seed=seed, device="cpu",
                    verbose=0)  # fmt: skip
        model.set_logger(Logger(None, []))  # SB3's default makes an empty SB3-<time> folder in /tmp per run
        model.learn(total_timesteps=steps, callback=Steps())
