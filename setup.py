"""Which packages install (metadata: pyproject.toml): every package under spore_kit/, found by
walking it, and cli/ and conf/ under project names, so nothing named plainly `cli` or `conf`
lands in site-packages; every YAML under conf/ comes along as the config groups' data."""
from setuptools import find_packages, setup

setup(
    packages=find_packages(include=["spore_kit", "spore_kit.*"]) + ["spore_kit_cli", "spore_kit_conf"],
    package_dir={"spore_kit_cli": "cli", "spore_kit_conf": "conf"},
    package_data={"spore_kit_conf": ["**/*.yaml"]},
)
