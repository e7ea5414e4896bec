"""spore-kit: biologically plausible plasticity rules on simulated robots, in closed loop."""

import gymnasium

__version__ = "0.1.0"

# spore-kit's tasks as gymnasium environments (spore_kit.gym_envs); gymnasium 1.x loads no plugins
for _name, _task in (("Reaching", "reaching"), ("LaneFollowing", "lane_following")):
    if f"spore_kit/{_name}-v0" not in gymnasium.registry:
        gymnasium.register(f"spore_kit/{_name}-v0", entry_point="spore_kit.compose:task_env", kwargs={"task": _task})
