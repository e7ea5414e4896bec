"""`spore-kit`: compose the config (Hydra), validate it, run, print where the results are.

Examples:
    spore-kit                              # the default job
    spore-kit synapse.cp=0.25 duration=60  # override anything
    spore-kit --cfg job                    # print the composed config and exit
"""

from __future__ import annotations

import logging
import sys

import hydra
from hydra.core.hydra_config import HydraConfig
from omegaconf import DictConfig

from spore_kit.errors import ConfigError
from spore_kit.experiment import run_experiment
from spore_kit_cli.compose import build_config, store_schemas

log = logging.getLogger("spore_kit")

store_schemas()


@hydra.main(version_base="1.3", config_path="pkg://spore_kit_conf", config_name="config")
def _main(cfg: DictConfig) -> None:
    hc = HydraConfig.get()
    try:
        run, groups = build_config(cfg, dict(hc.runtime.choices))
    except ConfigError as err:
        print(f"spore-kit: {err}", file=sys.stderr)
        sys.exit(2)
    out_dir = hc.runtime.output_dir
    try:
        run_experiment(run, out_dir=out_dir, **groups)
    except ConfigError as err:
        print(f"spore-kit: {err}", file=sys.stderr)
        sys.exit(2)
    print(f"spore-kit: results in {out_dir}")


def main() -> None:
    """Console entry point."""
    _main()
