"""psph_tools.turbulence against exact answers: the spectra file's per-unit-k conversion, a
Kolmogorov spectrum's flat compensated form, the injection rate of a linear E_in(t), the Mach
number of a velocity field of known rms, the inertial-range window."""
import h5py
import numpy as np
import pytest

from psph_tools import turbulence
from psph_tools.snapshot import Snapshot
from psph_tools.units import GADGET_UNITS


def write_spectra(path, k, shells, box=2.0, mean_h=0.05, time=3.0):
    with h5py.File(path, "w") as f:
        f.attrs["Time"], f.attrs["BoxSize"] = time, box
        f.attrs["GridSize"], f.attrs["MeanSmoothingLength"] = np.int32(16), mean_h
        f["k"], f["Modes"] = k, np.ones_like(k)
        for name in ("VelocityVolumeWeighted", "VelocityMassWeighted", "Density"):
            f[name] = shells


def test_spectra_are_per_unit_wavenumber_and_a_kolmogorov_spectrum_is_flat(tmp_path):
    box = 2.0
    k = 2 * np.pi / box * np.arange(0, 20, dtype=float)
    shells = np.zeros_like(k)
    shells[1:] = 0.3 * k[1:] ** (-5.0 / 3.0) * (2 * np.pi / box)  # E_s = E(k) dk
    write_spectra(tmp_path / "s.hdf5", k, shells, box)
    s = turbulence.load_spectra(tmp_path / "s.hdf5")
    assert s.volume[1:] == pytest.approx(0.3 * k[1:] ** (-5.0 / 3.0), rel=1e-14)
    mask = turbulence.inertial_range(s, 3.0, h_factor=4.0)
    # Above the driving (k > 2 pi 4 / L) and below 2 pi / (4 h): shells 4 ... 10 for L = 2, h = 0.05.
    assert np.flatnonzero(mask).tolist() == list(range(4, 11))
    assert turbulence.flatness(s.k, s.volume, mask) == pytest.approx(1.0, rel=1e-12)
    doubled = s.volume * np.where(np.arange(k.size) == 7, 2.0, 1.0)
    assert turbulence.flatness(s.k, doubled, mask) == pytest.approx(2.0, rel=1e-12)
    assert turbulence.relative_difference(doubled, s.volume, mask) == pytest.approx(1.0, rel=1e-12)


def test_mean_spectra_average_the_files(tmp_path):
    k = np.arange(5.0)
    for n, scale in enumerate((1.0, 3.0)):
        write_spectra(tmp_path / f"s_{n:03d}.hdf5", k, scale * np.ones(5), time=float(n))
    mean = turbulence.mean_spectra([turbulence.load_spectra(p) for p in sorted(tmp_path.glob("*.hdf5"))])
    assert mean.volume == pytest.approx(2.0 * 2.0 / (2 * np.pi) * np.ones(5), rel=1e-14)
    assert mean.time == 0.5


def test_injection_rate_is_the_slope_of_e_in():
    t = np.linspace(0.0, 10.0, 101)
    log = {"time": t, "E_in": 0.7 * t + 0.01 * np.sin(t)}
    rate, err = turbulence.injection_rate(log, 5.0, total_mass=2.0)
    # The sine adds at most 0.01 * 2 / 5 to the slope over [5, 10].
    assert rate == pytest.approx(0.35, abs=0.01 * 2 / 5 / 2.0)
    assert 0.0 < err < 0.01


def test_mach_number_of_a_known_field():
    rng = np.random.default_rng(1)
    n = 1000
    vel = rng.normal(size=(n, 3))
    vel *= 0.3 / np.sqrt(np.mean(np.sum(vel**2, axis=1)))  # rms speed 0.3
    snap = Snapshot(time=0.0, box=np.ones(3), units=GADGET_UNITS, ids=np.arange(n),
                    pos=rng.random((n, 3)), vel=vel, mass=np.full(n, 1.0 / n), u=np.full(n, 4.0))
    assert turbulence.mach_number(snap, 2.0) == pytest.approx(0.15, rel=1e-12)


def test_energy_closure_is_the_largest_residual_over_the_injected_energy():
    t = np.linspace(0.0, 1.0, 11)
    e_in, e_out = 2.0 * t, 0.5 * t
    log = {"E_tot": 1.0 + e_in - e_out, "E_in": e_in, "E_out": e_out}
    assert turbulence.energy_closure(log) < 1e-15  # roundoff of the sums
    log["E_tot"] = log["E_tot"] + 1e-3 * np.sin(np.pi * t)  # largest 1e-3 at t = 0.5
    assert turbulence.energy_closure(log) == pytest.approx(1e-3 / 2.0, rel=1e-12)
    log["time"] = t
    # only the rows at the given (synchronisation) times: t = 0, 0.2, 1 (sin(0.2 pi) = 0.588)
    assert turbulence.energy_closure(log, [0.0, 0.2, 1.0]) == pytest.approx(
        1e-3 * np.sin(0.2 * np.pi) / 2.0, rel=1e-12)


def test_flat_range_is_the_widest_run_within_the_tolerance():
    k = 2 * np.pi * np.arange(0, 40, dtype=float)
    e = np.zeros_like(k)
    e[1:] = k[1:] ** (-5.0 / 3.0)
    # Compensated: 1 on shells 4 ... 15, 1.4 on 16 ... 20 (still within 1.5 of 1), 3 beyond.
    e[16:21] *= 1.4
    e[21:] *= 3.0
    lo, hi = 2 * np.pi * 4, 2 * np.pi * 30
    assert turbulence.flat_range(k, e, lo, hi) == (k[4], k[20])
    # Shells 1 ... 3 (driving band) are excluded even though they are flat.
    assert turbulence.flat_range(k, e, lo, hi, tolerance=1.3) == (k[4], k[15])
    # A steep ramp (x 10 over shells 4 ... 20) leaves the level 3 of shells 21 ... 30 widest,
    # and the shells above k_max (31 ... 39, a noise plateau) do not count.
    e[4:21] = k[4:21] ** (-5.0 / 3.0) * np.linspace(1.0, 10.0, 17)
    assert turbulence.flat_range(k, e, lo, hi) == (k[21], k[30])
    assert turbulence.flat_range(k[:3], e[:3], lo, hi) is None
