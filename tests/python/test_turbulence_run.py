"""Driven turbulence runs (docs/turbulence.md) on a 12^3 lattice, a few dozen steps each: a run
continued from a restart set is bit for bit the uninterrupted one (snapshot, conservation log
with the driving's E_in, spectra), and on 2 and 4 ranks it agrees with 1 rank to roundoff (the driving
is a function of position and of the OU state, which every rank evolves alike).

One thread per rank, so psph is deterministic.
"""
import h5py
import numpy as np
import pytest

from conftest import continue_psph_run
from psph_tools.conservation import load_conservation
from psph_tools.rank_comparison import compare_runs

PARAMS = {"TimeMax": "0.3", "TimeBetSnapshot": "0.15", "MaxSizeTimestep": "0.01",
          "SphFormulation": "pressure-entropy", "TurbDriveAcceleration": "0.5",
          "TurbDriveCorrelationTime": "0.2", "TurbDriveUpdateTime": "0.02",
          "PowerSpectrumGrid": "12"}
SPECTRA = ("VelocityVolumeWeighted", "VelocityMassWeighted", "Density")
# On 2 or 4 ranks only the order of neighbour and rank sums differs: ~1e-12 after tens of steps
# (tests/mpi/rank_agreement.py); a driving that differed between ranks (another OU state, a
# mode missing) would change velocities at first order in a_drive dt ~ 1e-2.
ACROSS_RANKS_RTOL = 1e-9


@pytest.fixture(scope="module")
def ic(turbulence_ic):
    return turbulence_ic


@pytest.fixture(scope="module")
def reference(tmp_path_factory, ic, run_psph):
    return run_psph(tmp_path_factory.mktemp("turb_ref"), ic, **PARAMS)


def spectra(out, number):
    with h5py.File(out / "spectra" / f"snapshot_{number:03d}.hdf5") as f:
        return {name: f[name][...] for name in SPECTRA}


def test_driving_injects_energy_and_spectra_are_written(reference):
    log = load_conservation(reference / "conservation.txt")
    assert log["E_in"][0] == 0.0
    assert log["E_in"][-1] > 0.0 and log["E_kin"][-1] > 0.0
    for number in range(3):
        s = spectra(reference, number)
        assert all(np.all(np.isfinite(v)) for v in s.values())
    # The gridded kinetic energy lives mostly in the driven band 1 <= k L / 2 pi <= 3.
    e = spectra(reference, 2)["VelocityVolumeWeighted"]
    assert e[1:4].sum() > 0.5 * e.sum()


def test_continued_run_is_bitwise_the_uninterrupted_one(tmp_path, ic, run_psph, reference):
    first = run_psph(tmp_path, ic, **(PARAMS | {"TimeMax": "0.15"}))
    continue_psph_run(tmp_path, "0.15", "0.3")
    assert (first / "conservation.txt").read_bytes() == (reference / "conservation.txt").read_bytes()
    with h5py.File(first / "snapshot_002.hdf5") as a, h5py.File(reference / "snapshot_002.hdf5") as b:
        for name in ("Coordinates", "Velocities", "Entropy", "SmoothingLength"):
            assert np.array_equal(a["PartType0"][name][...], b["PartType0"][name][...]), name
    for name, values in spectra(first, 2).items():
        assert np.array_equal(values, spectra(reference, 2)[name]), name


@pytest.mark.parametrize("ranks", [2, 4])
def test_more_ranks_agree_with_one(tmp_path, ic, run_psph, reference, ranks):
    more = run_psph(tmp_path, ic, ranks=ranks, **PARAMS)
    fields, totals = compare_runs(reference, more, "snapshot_002.hdf5")
    assert max(fields.values()) < ACROSS_RANKS_RTOL, fields
    assert max(totals.values()) < ACROSS_RANKS_RTOL, totals
    a, b = load_conservation(reference / "conservation.txt"), load_conservation(more / "conservation.txt")
    assert np.max(np.abs(a["E_in"] - b["E_in"])) < ACROSS_RANKS_RTOL * a["E_in"][-1]
    for name, values in spectra(more, 2).items():
        ref = spectra(reference, 2)[name]
        assert np.max(np.abs(values - ref)) < ACROSS_RANKS_RTOL * ref.max(), name
