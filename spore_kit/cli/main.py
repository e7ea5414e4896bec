"""`spore-kit`: compose the config (Hydra), validate it, run, print where the results are.

Examples:
    spore-kit                              # the default job
    spore-kit synapse.cp=0.25 duration=60  # override anything
    spore-kit -m synapse.cp=0,1 seed=0,1   # a sweep (hydra/launcher=joblib: in parallel)
    spore-kit -m +experiment=kaiser2019/reaching_priors   # a preset sweep: the paper's Fig. 5
    spore-kit --cfg job                    # print the composed config and exit
    spore-kit task=lane_following --help   # this page for that command's config

In a sweep a job that raises is recorded (`failed.txt`) and the others go on; a job that
finished (`done.json`) is skipped when the same sweep runs again into the same directory.
SIGTERM, SIGINT or SIGUSR2 stop a run at its next checkpoint (`checkpoint_every`), exit status
128 + the signal; a sweep job so stopped (`interrupted.json`) resumes there when it runs again,
as a Slurm job requeued by submitit does.
Sweep jobs show no progress bar (parallel jobs' bars would overwrite each other): Hydra logs
each job's start, spore-kit its end.
"""

from __future__ import annotations

import contextlib
import dataclasses
import logging
import signal
import sys

import hydra
from hydra.core.hydra_config import HydraConfig
from hydra.types import RunMode
from omegaconf import DictConfig

from spore_kit.runtime.checkpoint import CheckpointError
from spore_kit.runtime.dir_lock import DirectoryLocked, hold
from spore_kit.runtime.signals import Interrupted, stop_requests
from spore_kit.errors import ConfigError, Violation, WriteError
from spore_kit.experiment import run_experiment
from spore_kit.plots import summary_of
from spore_kit.results import markers
from spore_kit.compose import build_config, store_schemas
from spore_kit.cli.help import help_text
from spore_kit.cli.overrides import check, command_line_overrides

log = logging.getLogger("spore_kit")

try:  # at import: sweep workers that unpickle `_main` need the schemas too
    store_schemas()  # every registered schema, the plugins' included
    _PLUGIN_ERROR: ConfigError | None = None
except ConfigError as _err:
    _PLUGIN_ERROR = _err


def _run(cfg: DictConfig, out_dir: str, sweep: bool = False) -> None:
    run, groups = build_config(cfg, dict(HydraConfig.get().runtime.choices))
    if sweep:  # parallel jobs' bars would overwrite each other: jobs log their start and end
        run = dataclasses.replace(run, progress=False, resume=run.resume or markers.resumable(out_dir))
    with stop_requests():  # held for the whole job: a signal after the simulation lets it finish
        run_experiment(run, out_dir=out_dir, **groups)
        summary_of(out_dir, groups["task"].performance, run.metrics_bin, run.control_dt)  # the run's figure, from its tables


@hydra.main(version_base="1.3", config_path="pkg://spore_kit_conf", config_name="config")
def _main(cfg: DictConfig) -> None:
    hc = HydraConfig.get()
    out_dir = hc.runtime.output_dir
    overrides = list(hc.overrides.task)
    if hc.mode != RunMode.MULTIRUN:
        try:
            _run(cfg, out_dir)
        except (ConfigError, CheckpointError, DirectoryLocked) as err:
            print(f"spore-kit: {err}", file=sys.stderr)
            sys.exit(2)
        except WriteError as err:  # not the input's fault: exit 1, what was written stays readable
            print(f"spore-kit: {err}", file=sys.stderr)
            sys.exit(1)
        except Interrupted as err:
            print(f"spore-kit: {err}", file=sys.stderr)
            sys.exit(err.exit_status)
        markers.mark_done(out_dir, overrides)
        print(f"spore-kit: results in {out_dir}")
        return
    try:
        done = markers.finished(out_dir, overrides)
    except FileExistsError as err:
        raise ConfigError([Violation("hydra.sweep.dir", hc.sweep.dir, f"{err}: sweep into a new directory")]) from None
    if done:
        print(f"spore-kit: job {hc.job.num} already done in {out_dir}, skipped")
        return
    try:
        _run(cfg, out_dir, sweep=True)
    except DirectoryLocked as err:  # another sweep runs this job: its directory is not ours to mark
        log.error("job %s refused: %s", hc.job.num, err)
        return
    except Interrupted as err:  # a signal: the job resumes when it runs again (submitit's requeue: now)
        markers.mark_interrupted(out_dir, err.t_s, signal.Signals(err.signum).name, err.resumable)
        log.error("job %s %s", hc.job.num, err)
        err.pass_on()
        sys.exit(err.exit_status)
    except Exception as err:  # one job's failure must not stop the sweep; collection reports it
        markers.mark_failed(out_dir, err)
        log.error("job %s failed: %s", hc.job.num, err)
        return
    markers.mark_done(out_dir, overrides)
    print(f"spore-kit: job {hc.job.num} results in {out_dir}")


def main() -> None:
    """Console entry point: overrides that Hydra cannot compose are refused in spore-kit's form."""
    if _PLUGIN_ERROR is not None:
        print(f"spore-kit: {_PLUGIN_ERROR}", file=sys.stderr)
        sys.exit(2)
    overrides = command_line_overrides(sys.argv[1:])
    bad = check(overrides)
    if bad:
        print(f"spore-kit: {ConfigError(bad)}", file=sys.stderr)
        sys.exit(2)
    if {"--help", "-h"} & set(sys.argv[1:]):
        print(help_text(overrides, __doc__), end="")
        return
    # a named output directory is locked before Hydra writes its config there (a sweep's for
    # the launcher's whole life); the run locks its own directory again (re-entrant)
    multirun = bool({"-m", "--multirun"} & set(sys.argv[1:]))
    key = "hydra.sweep.dir=" if multirun else "hydra.run.dir="
    named = [o.split("=", 1)[1] for o in overrides if o.startswith(key) and "${" not in o]
    inspecting = bool({"--cfg", "-c", "--info", "-i"} & set(sys.argv[1:]))
    try:
        with hold(named[-1]) if named and not inspecting else contextlib.nullcontext():
            _main()
    except DirectoryLocked as err:
        print(f"spore-kit: {err}", file=sys.stderr)
        sys.exit(2)


if __name__ == "__main__":
    main()
