"""The domain layer: a run on several MPI ranks gives the particles of the serial run.

With the distributed decomposition (docs/architecture.md, "Parallelism") the ranks' trees differ
from the serial one, so the sums over neighbours (and the reductions over ranks) are added in
another order: each differs by a few ulp, and after the run every field and conserved total must
agree with the serial run to 1e-10 relative (measured ~1e-13 here), far below the O(1 / N_ngb)
error of a missing or stale ghost.
"""
import pytest
from test_psph_run import perturbed_bcc_ic

from psph_tools.rank_comparison import compare_runs


@pytest.mark.parametrize("ranks", [2, 3])
def test_ranks_reproduce_serial_run(tmp_path, run_psph, ranks):
    ic = tmp_path / "ic.hdf5"
    perturbed_bcc_ic(ic)
    params = dict(TimeMax=0.02, UnitLength_in_cm=1, UnitMass_in_g=1, UnitVelocity_in_cm_per_s=1)
    (tmp_path / "serial").mkdir()
    (tmp_path / "parallel").mkdir()
    serial = run_psph(tmp_path / "serial", ic, **params)
    parallel = run_psph(tmp_path / "parallel", ic, ranks=ranks, **params)
    fields, totals = compare_runs(serial, parallel, "snapshot_001.hdf5")
    for name, difference in (fields | totals).items():
        assert difference <= 1e-10, name
    assert len(open(serial / "conservation.txt").readlines()) > 3


def test_one_process_without_mpirun_runs_without_mpi(tmp_path, run_psph):
    """psph started without a process manager makes no MPI call (mpi_session.hpp): an Open MPI
    point-to-point component that does not exist, which stops MPI_Init, does not stop it, and
    its snapshot and conservation log are bitwise those of the same run as one rank under
    mpirun (where MPI starts)."""
    ic = tmp_path / "ic.hdf5"
    perturbed_bcc_ic(ic)
    params = dict(TimeMax=0.01, UnitLength_in_cm=1, UnitMass_in_g=1, UnitVelocity_in_cm_per_s=1)
    (tmp_path / "direct").mkdir()
    (tmp_path / "mpirun").mkdir()
    direct = run_psph(tmp_path / "direct", ic, env={"OMPI_MCA_pml": "psph_no_such_component"},
                      **params)
    launched = run_psph(tmp_path / "mpirun", ic, under_mpirun=True, **params)
    fields, totals = compare_runs(launched, direct, "snapshot_001.hdf5")
    for what, difference in (fields | totals).items():
        assert difference == 0.0, what
    assert (direct / "conservation.txt").read_bytes() == (launched / "conservation.txt").read_bytes()
