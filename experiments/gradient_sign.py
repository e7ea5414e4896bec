"""Does SPORE's update point uphill in closed loop? The rule's drift against finite differences.

From a snapshot theta0 of a reaching run, synapse groups G(k, side): the synapses from the
pixels on one side of the ball's image to motor neuron k, where k's push direction points
towards the centre (cos > 0.5 between beta_k and the pixel-to-goal vector: "towards") or away
from it (cos < -0.5: "away"). For each group:
- finite difference: dR/dtheta_G ~ (R(theta0 + delta 1_G) - R(theta0 - delta 1_G)) / (2 delta),
  R the mean reward per control step of a frozen run (policy=file), over `--seeds` seeds;
- the rule: the mean change of theta over G during `--learn-s` of learning from theta0
  (policy=file policy.learn=true, c_p = 0, so the prior adds no drift), with and without the
  reward baseline (`synapse.baseline_tau`), over `--seeds` seeds.
The rule points uphill where its drift has the finite difference's sign.

    python experiments/gradient_sign.py --out results/gradient_sign

writes `fd.parquet`, `drift.parquet` and `summary.md` into --out (the snapshot's run too).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import pandas as pd

from spore_kit.decoders.circular import directions
from spore_kit.experiment import run_experiment
from spore_kit.runtime.tables import write_table, write_text
from spore_kit.compose import compose

BASE = ["task=reaching", "synapse.cp=0", "reward_norm_tau=750", "device=standalone", "progress=false"]
ARMS = {"baseline_tau_25": ["synapse.baseline_tau=25"], "no_baseline": ["synapse.baseline_tau=0"]}
_SIGN = {1: "plus", -1: "minus"}


def run(overrides: list[str], out: Path) -> Path:
    """One run of the composed config with `overrides`, written into `out`; its output dir."""
    config, groups = compose(overrides)
    run_experiment(config, **groups, out_dir=out)
    return out


def pixel_groups(width: int, n_motor: int) -> pd.DataFrame:
    """(pre, post, group) of the pixel-to-motor pairs in a "towards" or "away" group."""
    pre = np.arange(width * width)
    x, y = pre % width + 0.5 - width / 2, width / 2 - pre // width - 0.5
    to_goal = -np.stack([x, y]) / np.hypot(x, y)
    rows = []
    for k, d in enumerate(directions(n_motor).T):
        cos = d @ to_goal
        for side, chosen in (("towards", cos > 0.5), ("away", cos < -0.5)):
            rows.append(pd.DataFrame({"pre": pre[chosen], "post": k, "group": f"k{k}_{side}", "side": side}))
    return pd.concat(rows, ignore_index=True)


def perturbed(snapshot: pd.DataFrame, members: pd.DataFrame, delta: float, path: Path) -> Path:
    """A one-snapshot synapses.parquet: theta + delta on the pairs in `members`."""
    table = snapshot.copy()
    hit = table.set_index(["pre", "post"]).index.isin(members.set_index(["pre", "post"]).index)
    table.loc[hit, "theta"] += delta
    return write_table(table, path)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--snapshot-at", type=float, default=1000.0, help="s of learning (baseline arm) before theta0")
    ap.add_argument("--delta", type=float, default=0.5, help="theta step of the finite difference")
    ap.add_argument("--fd-s", type=float, default=200.0, help="s per frozen run")
    ap.add_argument("--learn-s", type=float, default=200.0, help="s of learning for the drift")
    ap.add_argument("--seeds", type=int, default=2)
    args = ap.parse_args(argv)
    out = args.out.resolve()
    t0 = args.snapshot_at
    source = out / "source"
    if not (source / "synapses.parquet").exists():
        run([*BASE, *ARMS["baseline_tau_25"], "seed=0", f"duration={t0}", f"metrics_bin={t0}", f"snapshot_every={t0}"],
            source)  # fmt: skip
    snapshot = pd.read_parquet(source / "synapses.parquet", filters=[("t_s", "==", t0)])
    _, groups_cfg = compose(BASE)
    members = pixel_groups(groups_cfg["task"].resolution, groups_cfg["network"].n_motor)

    def policy(path: Path, learn: bool) -> list[str]:
        return ["policy=file", f"policy.path={path}", f"policy.learn={str(learn).lower()}"]

    fd_rows = []
    for name, group in members.groupby("group", sort=False):
        for sign in (+1, -1):
            path = perturbed(snapshot, group, sign * args.delta, out / "theta" / f"{name}_{_SIGN[sign]}.parquet")
            for seed in range(args.seeds):
                job = out / "fd" / f"{name}_{_SIGN[sign]}_{seed}"
                run([*BASE, *policy(path, False), f"seed={seed}", f"duration={args.fd_s}", f"metrics_bin={args.fd_s}",
                     f"snapshot_every={args.fd_s}"], job)  # fmt: skip
                metrics = pd.read_parquet(job / "metrics.parquet")
                fd_rows.append({"group": name, "side": group.side.iloc[0], "sign": sign, "seed": seed,
                                "reward_mean": float(metrics[metrics.metric == "reward_mean"].value.mean())})  # fmt: skip
    fd = pd.DataFrame(fd_rows)
    write_table(fd, out / "fd.parquet")

    own = out / "theta" / "theta0.parquet"
    write_table(snapshot, own)
    drift_rows = []
    for arm, extra in ARMS.items():
        for seed in range(args.seeds):
            job = out / "learn" / f"{arm}_{seed}"
            run([*BASE, *extra, *policy(own, True), f"seed={seed}", f"duration={args.learn_s}",
                 f"metrics_bin={args.learn_s}", f"snapshot_every={args.learn_s}"], job)  # fmt: skip
            end = pd.read_parquet(job / "synapses.parquet", filters=[("t_s", "==", args.learn_s)])
            change = end.set_index(["pre", "post", "k"]).theta - snapshot.set_index(["pre", "post", "k"]).theta
            change = change.groupby(level=["pre", "post"]).mean().rename("dtheta").reset_index()
            per_group = members.merge(change, on=["pre", "post"]).groupby("group", sort=False).dtheta.mean()
            drift_rows += [{"arm": arm, "seed": seed, "group": g, "dtheta": v} for g, v in per_group.items()]
    drift = pd.DataFrame(drift_rows)
    write_table(drift, out / "drift.parquet")
    write_text(out / "summary.md", summary(fd, drift, args, t0))
    print((out / "summary.md").read_text())
    return 0


def summary(fd: pd.DataFrame, drift: pd.DataFrame, args, t0: float) -> str:
    """Per group: the finite difference and each arm's drift; the share of groups where they agree."""
    wide = fd.pivot_table(index=["group", "side", "seed"], columns="sign", values="reward_mean").reset_index()
    wide["slope"] = (wide[1] - wide[-1]) / (2 * args.delta)
    slope = wide.groupby(["group", "side"], sort=False).slope.agg(["mean", "sem"])
    arms = drift.groupby(["arm", "group"]).dtheta.agg(["mean", "sem"])
    lines = [f"# Rule drift against finite differences (reaching, theta0 at t = {t0:g} s of the baseline arm)", "",
             f"delta = {args.delta}, {args.fd_s:g} s per frozen run, {args.learn_s:g} s of learning, "
             f"{args.seeds} seeds; dR/dtheta in reward per step per unit theta.", "",
             "| group | dR/dtheta (FD) | " + " | ".join(f"drift, {a}" for a in ARMS) + " |",
             "|---|---|" + "---|" * len(ARMS)]  # fmt: skip
    for (group, side), row in slope.iterrows():
        cells = [f"{arms.loc[(a, group), 'mean']:+.3g} +- {arms.loc[(a, group), 'sem']:.2g}" for a in ARMS]
        lines.append(f"| {group} | {row['mean']:+.3g} +- {row['sem']:.2g} | " + " | ".join(cells) + " |")
    lines.append("")
    fd_sign = np.sign(slope["mean"].droplevel("side"))
    for arm in ARMS:
        agree = (np.sign(arms.loc[arm, "mean"].reindex(fd_sign.index)) == fd_sign).mean()
        corr = np.corrcoef(arms.loc[arm, "mean"].reindex(fd_sign.index), slope["mean"].to_numpy())[0, 1]
        lines.append(f"- {arm}: drift has the finite difference's sign in {agree:.0%} of {len(fd_sign)} groups; "
                     f"correlation {corr:+.2f}")  # fmt: skip
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    raise SystemExit(main())
