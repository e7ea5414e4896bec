#!/usr/bin/env bash
# The README's set-up alone, timed: a fresh clone of this repository into DIR (default: a temporary
# directory), `python3 -m venv .venv && .venv/bin/pip install .`, then the default job on an empty
# compile cache. Prints install_s, the venv's size and package count, job_s. Run with nothing else
# running (docs/performance.md).
#   bash benchmarks/fresh_install.sh [DIR]
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
dir="${1:-$(mktemp -d)}"
git clone -q "$repo" "$dir/src" && cd "$dir/src"
start=$(date +%s.%N)
python3 -m venv .venv && .venv/bin/pip install -q . > "$dir/install.log" 2>&1
echo "install_s $(echo "$(date +%s.%N) - $start" | bc)"
echo "venv $(du -sh .venv | cut -f1), $(.venv/bin/pip list 2>/dev/null | tail -n +3 | wc -l) packages"
start=$(date +%s.%N)
.venv/bin/spore-kit cache_dir="$dir/cache" hydra.run.dir="$dir/run" > "$dir/job.log" 2>&1
echo "job_s $(echo "$(date +%s.%N) - $start" | bc)"
