"""The results format, in one package: what a run writes, what collection joins, what reading needs.

A job directory holds `metrics.parquet` (t_s, metric, value), `synapses.parquet` (t_s, pre,
post, k, theta, w), `task.json` (the task's declaration), `timing.json`, the status markers `done.json` / `failed.txt` and Hydra's
`.hydra/`. A collected sweep (`spore-kit-collect`) holds `sweep.parquet`, `snapshots.parquet`
and `jobs.yaml`, small enough to keep in `results/` without the job directories.

- `files`: the file names and their readers; `markers`: a job's status markers;
- `collect`: joining a multirun's jobs into the three files;
- `tables`: a collected sweep's metrics and snapshots, by condition;
- `stats`: per-job means and seed-paired comparisons.

Reading needs neither Brian2 nor the plugins: what it needs from a rule or a task is in the
tables, the job's config or its task declaration (`recorded_task`; a sweep run before runs
recorded one falls back on the registered task in `reproduction.task_declaration`).
"""

from spore_kit.results.files import (JOBS, METRICS, SNAPSHOTS, SWEEP, SYNAPSES, TASK, TaskDeclaration, hydra_choices,
                                     job_choices, job_config, read_parquet, read_yaml, recorded_task)
from spore_kit.results.stats import (WINDOWS, against_reference, half_level, job_means, mean_sem, performance_table,
                                     reference_level, signed_rank_p, versus_sweep)
from spore_kit.results.tables import (condition_label, conditions, full_bins, load_sweep, load_synapses, read_snapshots,
                                      snapshot_times, spread_times, weights_of_theta)

__all__ = ["SWEEP", "SNAPSHOTS", "JOBS", "METRICS", "SYNAPSES", "TASK", "TaskDeclaration", "read_parquet", "read_yaml",
           "job_config", "job_choices", "hydra_choices", "recorded_task", "load_sweep", "conditions", "condition_label", "snapshot_times", "spread_times",
           "weights_of_theta", "read_snapshots", "load_synapses", "full_bins", "job_means", "performance_table",
           "WINDOWS", "against_reference", "versus_sweep", "half_level", "reference_level", "mean_sem", "signed_rank_p"]
