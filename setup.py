"""Which packages install (metadata: pyproject.toml): every package under spore_kit/ (the
command-line layer is spore_kit.cli), found by walking it, conf/ under a project name, so
nothing named plainly `conf` lands in site-packages, and the command-line layer's old name
`spore_kit_cli` (compat/, deprecated); every YAML under conf/ comes along as the config groups' data, and the
generated code's templates (spore_kit/runtime/templates, support_code) as the runtime's. The
environment's per-step kernels (`*.pyx`) compile here, at install, not at a run's start."""
import os
from pathlib import Path

from Cython.Build import cythonize
from setuptools import Extension, find_packages, setup

kernels = [Extension(str(p.with_suffix("")).replace("/", "."), [str(p)], extra_compile_args=["-O3"])
           for p in sorted(Path("spore_kit").rglob("*.pyx"))]  # fmt: skip

setup(
    packages=find_packages(include=["spore_kit", "spore_kit.*"]) + ["spore_kit_conf", "spore_kit_cli"],
    package_dir={"spore_kit_conf": "conf", "spore_kit_cli": "compat/spore_kit_cli"},
    package_data={"spore_kit_conf": ["**/*.yaml"], "spore_kit.runtime": ["templates/**/*.cpp", "support_code/*"]},
    exclude_package_data={"": ["*.c"]},  # cythonize's intermediate C; the kernels install compiled
    # Cython's support code (memoryviews, ...) compiles once, in a module the kernels share,
    # instead of once per kernel: half the build; the kernels compile in parallel
    ext_modules=cythonize([*kernels, Extension("spore_kit._cython_shared", [])], language_level=3, quiet=True,
                          shared_utility_qualified_name="spore_kit._cython_shared"),
    options={"build_ext": {"parallel": os.cpu_count() or 1}},
)
