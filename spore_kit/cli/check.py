"""`spore-kit-check synapse=NAME [KEY=VALUE ...]`: a plasticity rule checked against the rule
contract on a tiny closed loop (`spore_kit.check`), as gymnasium's `check_env` checks an
environment. Prints one line per broken promise and exits 1, or one line saying it passes;
a rule or key that does not compose ends it with one line, exit status 2."""

from __future__ import annotations

import argparse
import sys

from spore_kit import registry
from spore_kit.check import DEVICES, check_rule
from spore_kit.cli import overrides

__all__ = ["main"]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="spore-kit-check", description=" ".join(__doc__.split("\n\n")[0].split()))
    ap.add_argument("overrides", nargs="+", metavar="KEY=VALUE", help="synapse=NAME and any config overrides")
    ap.add_argument("--device", choices=DEVICES, action="append", help="check on this device only (repeatable; "
                                                                       "default: both)")  # fmt: skip
    args = ap.parse_args(argv)
    rules = [o.split("=", 1)[1] for o in args.overrides if o.startswith("synapse=")]
    if len(rules) != 1:
        ap.error("give the rule as one synapse=NAME")
    rest = [o for o in args.overrides if not o.startswith("synapse=")]
    registry.import_all()
    bad = overrides.check(args.overrides)
    if bad:
        print(f"spore-kit-check: {bad[0]}", file=sys.stderr)
        return 2
    problems = check_rule(rules[0], rest, devices=args.device or DEVICES)
    for problem in problems:
        print(f"synapse={rules[0]}: {problem}")
    if not problems:
        print(f"synapse={rules[0]}: meets the rule contract on {', '.join(args.device or DEVICES)}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
