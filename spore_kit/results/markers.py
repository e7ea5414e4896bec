"""Job status markers in a job's output directory: `done.json` when it finished, `failed.txt`
(the traceback) when it raised, `interrupted.json` when a signal stopped it at a checkpoint. A
re-run sweep skips done jobs and resumes interrupted ones; collection reports the rest."""

from __future__ import annotations

import json
import traceback
from pathlib import Path

from spore_kit.run import keys_that
from spore_kit.runtime.tables import write_text

__all__ = ["DONE", "FAILED", "HOW_NOT_WHAT", "INTERRUPTED", "finished", "mark_done", "mark_failed",
           "mark_interrupted", "resumable", "status"]

DONE, FAILED, INTERRUPTED = "done.json", "failed.txt", "interrupted.json"
HOW_NOT_WHAT = keys_that("nothing")  # overrides that do not make a job another job (resume, progress)


def _job(overrides: list[str]) -> list[str]:
    return sorted(o for o in overrides if o.split("=", 1)[0].lstrip("+~") not in HOW_NOT_WHAT)


def mark_done(job_dir: str | Path, overrides: list[str]) -> None:
    """Record that the job with these command-line overrides finished (and clear a failure)."""
    job_dir = Path(job_dir)
    (job_dir / FAILED).unlink(missing_ok=True)
    (job_dir / INTERRUPTED).unlink(missing_ok=True)
    write_text(job_dir / DONE, json.dumps({"overrides": _job(overrides)}, indent=2))


def mark_failed(job_dir: str | Path, error: BaseException) -> None:
    """Record the job's exception (its last line is what collection reports)."""
    job_dir = Path(job_dir)
    job_dir.mkdir(parents=True, exist_ok=True)
    (job_dir / DONE).unlink(missing_ok=True)
    text = "".join(traceback.format_exception(error)) + f"{type(error).__name__}: {' '.join(str(error).split())}\n"
    write_text(job_dir / FAILED, text)


def mark_interrupted(job_dir: str | Path, t_s: float, signal_name: str, resumable: bool) -> None:
    """Record that a signal stopped the job at `t_s` (resumable: at a checkpoint written then)."""
    write_text(Path(job_dir) / INTERRUPTED, json.dumps({"t_s": t_s, "signal": signal_name, "resumable": resumable}))


def _interrupted(job_dir: str | Path) -> dict | None:
    """`mark_interrupted`'s record, if the job has one."""
    marker = Path(job_dir) / INTERRUPTED
    return json.loads(marker.read_text()) if marker.exists() else None


def resumable(job_dir: str | Path) -> bool:
    """Whether a signal stopped the job at a checkpoint, so that its next run resumes there."""
    stop = _interrupted(job_dir)
    return stop is not None and bool(stop["resumable"])


def finished(job_dir: str | Path, overrides: list[str]) -> bool:
    """Whether this job directory holds a finished run of these overrides (`resume` and
    `progress` aside).

    Raises:
        FileExistsError: it holds a finished run of other overrides.
    """
    marker = Path(job_dir) / DONE
    if not marker.exists():
        return False
    done = json.loads(marker.read_text())["overrides"]
    if done != _job(overrides):
        raise FileExistsError(f"{job_dir} holds a finished job with other overrides {done}")
    return True


def status(job_dir: str | Path) -> str | None:
    """None if the job finished, else why not ("failed: ...", "unfinished")."""
    job_dir = Path(job_dir)
    if (job_dir / DONE).exists():
        return None
    if (job_dir / FAILED).exists():
        return "failed: " + (job_dir / FAILED).read_text().strip().splitlines()[-1]
    stop = _interrupted(job_dir)
    if stop is not None:
        return f"interrupted by {stop['signal']} at t = {stop['t_s']:g} s" + (", resumable" if stop["resumable"] else "")
    return "unfinished (no done marker)"
