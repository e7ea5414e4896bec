"""Every registered option of every config group meets its group's contract (the `base.py` of
its package), on the real simulators: tasks, sensors, encoders, decoders and policies here,
rules in tests/test_rules.py."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from spore_kit.compose import compose
from spore_kit.decoders.base import DecoderConfig
from spore_kit.errors import ConfigError
from spore_kit.registry import contracts, import_all, registered
from spore_kit.schema import Schema
from spore_kit.sensors.base import Events, Sensor
from spore_kit.tasks.base import StepResult, Task, TaskConfig
from recordings import inputs

import_all()
REGISTRY = registered()
TASKS = sorted(REGISTRY["task"])
# a composition whose task takes each action kind: the tasks' defaults, and task=gym on an
# environment with a Box action space (its kind depends on the environment)
ACTION_OF_TASK = {t: compose([f"task={t}", *inputs(t)])[1]["task"].action for t in TASKS}
TASK_OF_ACTION = {a: [f"task={t}", *inputs(t)] for t, a in ACTION_OF_TASK.items()}
TASK_OF_ACTION["box"] = ["task=gym", "task.env_id=Pendulum-v1", "encoder=population"]


def _options(group):
    return sorted(REGISTRY[group])


@pytest.mark.parametrize("group", sorted(REGISTRY))
def test_every_option_is_a_schema_whose_defaults_are_valid_or_name_what_is_missing(group):
    for name, cls in REGISTRY[group].items():
        assert issubclass(cls, Schema), f"{group}={name}"
        try:
            cfg = cls()
        except ConfigError as err:  # an option with a required input (policy=file: path)
            fields = {f.name for f in dataclasses.fields(cls)}
            assert {v[0] for v in err.violations} <= fields, f"{group}={name}: {err}"
            continue
        assert not list(cfg.check()), f"{group}={name}: its defaults break its own rules"


@pytest.mark.parametrize("task", TASKS)
def test_every_task_builds_resets_and_steps_with_its_decoders_action(task):
    run, groups = compose([f"task={task}", *inputs(task)])
    cfg = groups["task"]
    assert isinstance(cfg, TaskConfig) and cfg.action == groups["decoder"].action
    env = cfg.build()
    try:
        assert isinstance(env, Task)
        frame = env.reset(np.random.default_rng(0))
        assert frame.shape == env.frame_shape and np.issubdtype(frame.dtype, np.floating)
        decoder = groups["decoder"].build(groups["network"].n_motor, run.dt_s, int(run.control_dt / run.dt))
        action = decoder.decode(np.zeros((int(run.control_dt / run.dt), groups["network"].n_motor), np.int32))
        result = env.step(action, run.control_s)
        assert isinstance(result, StepResult) and result.frame.shape == env.frame_shape
        assert np.isfinite(result.reward) and set(result.counts) == set(env.count_names)
        # the learning curves' metric is one the tables will hold
        assert cfg.performance in {*env.count_names, *env.bin_metrics(), "reward_mean"}
        if not cfg.resumable:  # and checkpoint_every is refused for it (test_gym.py)
            with pytest.raises(NotImplementedError):
                env.state()
            return
        state = env.state()
        after = env.step(action, run.control_s)
        env.restore(state)
        again = env.step(action, run.control_s)
        np.testing.assert_array_equal(after.frame, again.frame)  # state/restore continue exactly
    finally:
        env.close()


@pytest.mark.parametrize("decoder", _options("decoder"))
def test_every_decoder_drives_the_task_of_its_action_and_no_other(decoder):
    cls = REGISTRY["decoder"][decoder]
    assert issubclass(cls, DecoderConfig) and cls.action in TASK_OF_ACTION, f"no task takes {cls.action}"
    compose([*TASK_OF_ACTION[cls.action], f"decoder={decoder}"])
    for task in TASKS:
        if ACTION_OF_TASK[task] != cls.action:
            with pytest.raises(ConfigError, match=f"decoder='{decoder}': gives {cls.action} actions"):
                compose([f"task={task}", *inputs(task), f"decoder={decoder}"])


def test_the_observation_sensor_hands_the_observation_to_a_spike_drawing_encoder():
    run, groups = compose(["task=gym"])
    env = groups["task"].build()
    try:
        camera, coder = groups["sensor"].build(), groups["encoder"].build(env.frame_shape)
        rng = np.random.default_rng(1)
        camera.reset(env.reset(rng), rng)
        coder.reset(rng)
        counts = np.zeros((int(run.control_dt / run.dt), coder.n_neurons), np.int32)
        frame = env.step(np.array([1]), run.control_s).frame
        sample = camera.events(frame, 0.0, run.control_s)
        assert len(sample) == 0 and np.array_equal(sample.values, frame.reshape(-1))
        coder.encode(sample, 0.0, run.dt_s, counts)
        assert counts.sum() > 0  # 4 values x ~2.5 fields near 100 Hz for 20 ms: ~20 spikes expected
    finally:
        env.close()


@pytest.mark.parametrize("sensor", [s for s in _options("sensor") if getattr(REGISTRY["sensor"][s], "gives", "events") == "events"])
def test_every_sensor_turns_frames_into_events(sensor):
    task = {"poisson": "pattern_matching", "recorded": "labelled_recording"}.get(sensor, "reaching")
    run, groups = compose([f"task={task}", f"sensor={sensor}", *inputs(sensor)])
    env = groups["task"].build()
    try:
        camera = groups["sensor"].build()
        assert isinstance(camera, Sensor)
        rng = np.random.default_rng(1)
        camera.reset(env.reset(rng), rng)
        coder = groups["encoder"].build(env.frame_shape)
        steps = int(run.control_dt / run.dt)
        counts = np.zeros((steps, coder.n_neurons), np.int32)
        decoder = groups["decoder"].build(groups["network"].n_motor, run.dt_s, steps)
        total = 0
        for k in range(50):
            action = decoder.decode((rng.random((steps, groups["network"].n_motor)) < 0.3).astype(np.int32))
            t0 = k * run.control_s
            events = camera.events(env.step(action, run.control_s).frame, t0, t0 + run.control_s)
            assert isinstance(events, Events)
            if len(events):
                assert (events.t_s >= t0 - 1e-12).all() and (events.t_s <= t0 + run.control_s + 1e-12).all()
            coder.encode(events, t0, run.dt_s, counts)  # every encoder of the task takes them
            assert (counts >= 0).all() and (counts.sum() > 0) == (len(events) > 0)  # spikes iff events
            total += len(events)
        assert total > 0
    finally:
        env.close()


@pytest.mark.parametrize("group", sorted(set(REGISTRY) & set(contracts())))
def test_every_option_subclasses_its_groups_contract_and_declares_what_others_ask_of_it(group):
    """What `run.check_compatible` reads is declared on the config side of each group's contract
    (its `base.py`), never probed: a sensor's `gives`, an encoder's `reads`, a decoder's and a
    task's `action`, a task's `physics_dt`, frame checks."""
    base = contracts()[group]
    declared = {"sensor": ("gives", "record", "check_frame"), "encoder": ("reads", "check_frame"),
                "decoder": ("action", "check_motors", "check_task"),
                "task": ("action", "performance", "physics_dt", "resumable", "criterion"),
                "synapse": ("update_period_ms", "frozen", "check_timing"), "policy": ("agent", "learns", "check_task")}[group]
    for name, cls in REGISTRY[group].items():
        assert issubclass(cls, base), f"{group}={name} does not subclass {base.__qualname__}"
        for attr in declared:
            assert attr in vars(base) or attr in base.__annotations__, f"{base.__qualname__} declares no {attr}"
            assert hasattr(cls, attr), f"{group}={name}: {attr}"
    kinds = {"sensor": "gives", "encoder": "reads"}
    if group in kinds:
        assert {getattr(cls, kinds[group]) for cls in REGISTRY[group].values()} == {"events", "observation"}


def test_a_plugin_outside_its_groups_contract_is_lent_its_defaults_with_a_deprecation_warning():
    from spore_kit import registry
    from spore_kit.sensors.base import SensorConfig

    class OldSensor:  # a plugin written before the contracts: no SensorConfig
        def build(self):
            return None

    try:
        with pytest.warns(DeprecationWarning, match="does not subclass spore_kit.sensors.base.SensorConfig"):
            registry.register("sensor", "_old_sensor")(OldSensor)
        assert OldSensor.gives == "events" and OldSensor.record is False
        assert list(OldSensor().check_frame((4, 4))) == [] and OldSensor.build is not SensorConfig.build
    finally:
        registry._REGISTRY["sensor"].pop("_old_sensor", None)
