#!/usr/bin/env bash
# `scripts/bench hydro`: one density + force evaluation on 2.5e5 particles (cubic/48 and
# quintic/128, Google Benchmark, counter updates_per_cpu_s), the paper-size Sod run, and the cost
# of a step with 1% of the particles active on a 2.5e5-particle Sedov blast relative to a step
# with all active, before and after the run's first synchronisation (scripts/bench_active_step.py).
set -euo pipefail
source "$(dirname "$0")/lib.sh"
"$PSPH_BUILD/bench_hydro" "$@"
"$PSPH_PYTHON" "$PSPH_ROOT/scripts/bench_sod.py" --psph "$PSPH_BUILD/psph"
"$PSPH_PYTHON" "$PSPH_ROOT/scripts/bench_active_step.py" --psph "$PSPH_BUILD/psph"
