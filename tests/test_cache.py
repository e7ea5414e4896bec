"""Compiled-code slots on the real file system: exclusive, and a new slot starts as a copy of
the latest idle one (file times kept, a run's outputs left out), never of one in use, except
one of the same code whose build is done (waited for)."""

from __future__ import annotations

import os
import threading
import time

from spore_kit.runtime.cache import TRANSIENT, built, locked_slot


def _fill(directory, name, text, mtime):
    path = directory / name
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)
    os.utime(path, (mtime, mtime))
    return path


def test_a_held_slot_is_not_given_twice(tmp_path):
    with locked_slot(tmp_path, "m") as first, locked_slot(tmp_path, "m") as second:
        assert (first.name, second.name) == ("m-0", "m-1")
    with locked_slot(tmp_path, "m") as again:
        assert again.name == "m-0"


def test_a_new_slot_is_seeded_from_the_latest_idle_one_with_file_times(tmp_path):
    with locked_slot(tmp_path, "old") as old:
        _fill(old, "objects.o", "old model", 1_000_000)
    with locked_slot(tmp_path, "recent") as recent:
        _fill(recent, "objects.o", "recent model", 2_000_000)
        _fill(recent, "code_objects/a.cpp", "source", 2_000_000)
        _fill(recent, "results/last_run", "a run's output", 2_000_000)
        _fill(recent, "make.deps", "header dependencies", 2_000_000)
    with locked_slot(tmp_path, "new", seed_from=("*-*",)) as new:
        assert (new / "objects.o").read_text() == "recent model"
        assert (new / "code_objects" / "a.cpp").stat().st_mtime == 2_000_000  # make sees it as built
        assert not (new / "results").exists() and not (new / "make.deps").exists()
    with locked_slot(tmp_path, "new", seed_from=("*-*",)) as reused:  # an existing slot is not refilled
        (reused / "objects.o").write_text("compiled here")
    with locked_slot(tmp_path, "new", seed_from=("*-*",)) as reused:
        assert (reused / "objects.o").read_text() == "compiled here"


def test_a_slot_in_use_is_never_copied(tmp_path):
    with locked_slot(tmp_path, "busy") as busy:
        _fill(busy, "objects.o", "being written", 1_000_000)
        with locked_slot(tmp_path, "new", seed_from=("*-*",)) as new:
            assert sorted(p.name for p in new.iterdir()) == [".building", ".lock"]


def test_a_new_slot_is_seeded_from_its_family_before_the_latest_of_any(tmp_path):
    with locked_slot(tmp_path, "fam-a") as kin:
        _fill(kin, "objects.o", "same network", 1_000_000)
    with locked_slot(tmp_path, "other-b") as latest:
        _fill(latest, "objects.o", "another network", 2_000_000)
    with locked_slot(tmp_path, "fam-c", seed_from=("fam-*-*", "*-*")) as new:
        assert (new / "objects.o").read_text() == "same network"
    with locked_slot(tmp_path, "new-d", seed_from=("new-*-*", "*-*")) as new:  # no kin: the latest of any
        assert (new / "objects.o").read_text() in ("another network", "same network")


def test_a_parallel_job_of_the_same_code_copies_the_held_slot_once_its_build_is_done(tmp_path):
    building, done_at = threading.Event(), []

    def first_job():
        with locked_slot(tmp_path, "same", seed_from=("*-*",)) as slot:
            _fill(slot, "makefile", "the build has begun", 1_000_000)
            building.set()
            time.sleep(0.5)
            _fill(slot, "main", "the binary", 1_000_000)
            done_at.append(time.monotonic())
            built(slot)
            time.sleep(0.5)  # the job runs on, holding its slot

    job = threading.Thread(target=first_job)
    job.start()
    assert building.wait(5)
    with locked_slot(tmp_path, "same", seed_from=("*-*",)) as second:
        copied_at = time.monotonic()
        assert second.name == "same-1" and (second / "main").read_text() == "the binary"
    job.join()
    assert done_at and copied_at >= done_at[0]


def test_a_running_jobs_transient_files_are_never_copied(tmp_path):
    """A job that runs on in its slot loads each run's library from a copy it deletes at once:
    a slot copied meanwhile skips such files rather than failing on one that vanished."""
    with locked_slot(tmp_path, "same") as slot:
        _fill(slot, "main", "the binary", 1_000_000)
        _fill(slot, f"{TRANSIENT}main-1-0.so", "a run's library, deleted once loaded", 1_000_000)
        built(slot)
        with locked_slot(tmp_path, "same", seed_from=("*-*",)) as second:
            assert sorted(p.name for p in second.iterdir()) == [".building", ".lock", "main"]
