# Shared helpers for the psph scripts (sourced, not run).
PSPH_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
PSPH_BUILD="${PSPH_BUILD:-$PSPH_ROOT/build}"
PSPH_VENV="$PSPH_ROOT/.venv"
PSPH_PYTHON="$PSPH_VENV/bin/python"

psph_say() { printf '\033[1m[psph]\033[0m %s\n' "$*"; }
psph_die() { printf '[psph] error: %s\n' "$*" >&2; exit 1; }

# mpirun with the flags this machine needs: --allow-run-as-root as root, --oversubscribe
# when more ranks are asked for than there are cores, --bind-to none (Open MPI binds every job
# to cores from core 0, so jobs side by side would share them) and mpi_yield_when_idle (waiting
# ranks give up the core instead of spinning); the reasons are in scripts/psph_tools/mpirun.py.
# Usage: psph_mpirun NP command...
psph_mpirun() {
  local np="$1"; shift
  local flags=(--bind-to none --mca mpi_yield_when_idle 1)
  [ "$(id -u)" = 0 ] && flags+=(--allow-run-as-root)
  [ "$np" -gt "$(nproc)" ] && flags+=(--oversubscribe)
  OMPI_MCA_rmaps_base_oversubscribe=1 mpirun "${flags[@]}" -np "$np" "$@"
}
