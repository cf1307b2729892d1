#!/usr/bin/env bash
# `scripts/bench hydro`: one density + force evaluation on 2.5e5 particles (cubic/48 and
# quintic/128, Google Benchmark, counter updates_per_cpu_s) and the paper-size Sod run.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
"$PSPH_BUILD/bench_hydro" "$@"
"$PSPH_PYTHON" "$PSPH_ROOT/scripts/bench_sod.py" --psph "$PSPH_BUILD/psph"
