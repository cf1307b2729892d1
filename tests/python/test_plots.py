"""plot_sod.py and plot_sedov.py on synthetic snapshots whose fields are the exact solutions."""

import numpy as np
import pytest

import plot_sedov
import plot_sod
from psph_tools.sod import sod_metrics
from psph_tools.riemann import sod_tube_exact
from psph_tools.sedov import SedovBlast
from psph_tools.snapshot import load_snapshot
from psph_tools.units import BOLTZMANN_ERG_PER_K, GADGET_UNITS, MEGAYEAR_S, PROTON_MASS_G

GAMMA = 5.0 / 3.0


def sod_snapshot(path, write_snapshot, t=0.2, density_offset=0.0, n=3000):
    """Particles at random x carrying the exact Sod-tube state at time t (dimensionless units)."""
    rng = np.random.default_rng(7)
    pos = rng.uniform(0.0, 1.0, (n, 3)) * [2.0, 0.5, 0.5]
    rho, v, p = sod_tube_exact(pos[:, 0], t, GAMMA)
    vel = np.zeros((n, 3))
    vel[:, 0] = v
    return write_snapshot(path, t, (2.0, 0.5, 0.5), pos, vel, np.full(n, 1e-4), p / ((GAMMA - 1.0) * rho),
                          units=(1.0, 1.0, 1.0), Density=rho + density_offset, Pressure=p,
                          SmoothingLength=np.full(n, 0.02)), pos


def test_sod_l1_is_zero_for_the_exact_solution(tmp_path, write_snapshot, capsys):
    path, pos = sod_snapshot(tmp_path / "sod.hdf5", write_snapshot)
    m = sod_metrics(load_snapshot(path), GAMMA, margin=0.02)
    assert m.particles == np.count_nonzero((pos[:, 0] > 0.5) & (pos[:, 0] < 1.5))
    assert (m.l1_rho, m.l1_vx, m.l1_p) == (0.0, 0.0, 0.0)
    # The exact state is constant on the plateau and continuous in P across the contact.
    assert (m.p_star, m.u_star) == (m.p_star_exact, m.u_star_exact)
    assert m.contact_blip == 0.0
    assert plot_sod.main([str(path), "-o", str(tmp_path / "sod.png")]) == 0
    assert "L1 errors over 0.5 < x < 1.5" in capsys.readouterr().out
    assert (tmp_path / "sod.png").stat().st_size > 10_000


def test_sod_l1_measures_an_offset(tmp_path, write_snapshot):
    # A constant density error c gives L1(rho) = c (float64 roundoff of the sum -> 1e-12).
    path, _ = sod_snapshot(tmp_path / "sod.hdf5", write_snapshot, density_offset=0.01)
    m = sod_metrics(load_snapshot(path), GAMMA, margin=0.02)
    assert m.l1_rho == pytest.approx(0.01, rel=1e-12)
    assert m.l1_vx == 0.0 and m.l1_p == 0.0


def sedov_snapshot(path, write_snapshot, n=20000, pc=False):
    """Uniformly placed particles carrying the Sedov solution at 20 Myr.

    GADGET units, or with pc=True the length unit pc instead of kpc (same mass and velocity
    units: lengths x 1000, times x 1000, densities x 1e-9, energies unchanged).
    """
    rng = np.random.default_rng(8)
    pos = rng.uniform(0.0, 6.0, (n, 3))
    rho0 = 0.5 * PROTON_MASS_G / GADGET_UNITS.density_cgs
    blast = SedovBlast(6.78e53 / GADGET_UNITS.energy_erg, rho0, GAMMA)
    t = 20.0 * MEGAYEAR_S / GADGET_UNITS.time_s
    d = pos - 3.0
    r = np.linalg.norm(d, axis=1)
    rho, v, p = blast.profiles(r, t, p_ambient=1e-6)
    scale = 1000.0 if pc else 1.0
    path = write_snapshot(path, t * scale, 6.0 * scale, pos * scale, v[:, None] * d / r[:, None],
                          np.full(n, rho0 * 216.0 / n), p / ((GAMMA - 1.0) * rho),
                          units=(GADGET_UNITS.length_cm / scale, GADGET_UNITS.mass_g,
                                 GADGET_UNITS.velocity_cm_per_s), Density=rho / scale**3)
    return path, blast, t


def test_sedov_shock_radius_and_plot(tmp_path, write_snapshot, capsys):
    # The binned median density peaks in the bin holding R or the one just inside it, whose
    # centres are within 0.5 and 1.5 bin widths of the analytic radius.
    path, blast, t = sedov_snapshot(tmp_path / "sedov.hdf5", write_snapshot)
    snap = load_snapshot(path)
    assert plot_sedov.blast_for(snap, 6.78e53, GAMMA).rho0 == pytest.approx(blast.rho0, rel=1e-12)
    out = tmp_path / "sedov.png"
    measured = plot_sedov.plot_sedov(snap, blast, out, bin_width=0.01, energy_error=1.2e-4)
    assert abs(measured - blast.shock_radius(t)) <= 1.5 * 0.01
    assert out.stat().st_size > 10_000
    assert plot_sedov.main([str(path), "-o", str(out), "--energy-error", "1e-4"]) == 0
    assert "shock radius measured" in capsys.readouterr().out


def test_sedov_radius_in_kpc_for_any_length_unit(tmp_path, write_snapshot):
    # The same blast stored with pc as length unit must give the same kpc radius and the same
    # binned median density (unit conversion roundoff -> 1e-12).
    radii = []
    for pc in (False, True):
        path, _, _ = sedov_snapshot(tmp_path / f"sedov{pc}.hdf5", write_snapshot, n=5000, pc=pc)
        snap = load_snapshot(path)
        blast = plot_sedov.blast_for(snap, 6.78e53, GAMMA)
        r, (v, n, temp) = plot_sedov.particle_profiles(snap, GAMMA, 1.0)
        radii.append((plot_sedov.plot_sedov(snap, blast, tmp_path / "s.png", 0.05),
                      blast.shock_radius(snap.time) * plot_sedov.kpc_per_length_unit(snap), n, temp))
    assert radii[0][0] == pytest.approx(radii[1][0], rel=1e-12)
    assert radii[0][1] == pytest.approx(radii[1][1], rel=1e-12)
    np.testing.assert_allclose(radii[0][2], radii[1][2], rtol=1e-12)
    np.testing.assert_allclose(radii[0][3], radii[1][3], rtol=1e-12)


def test_sedov_analytic_temperature_behind_shock(tmp_path, write_snapshot):
    # Strong shock: T2 = mu m_p P2 / (rho2 k) = 2 (gamma - 1) mu m_p D^2 / ((gamma + 1)^2 k),
    # D = dR/dt in cm/s. Checks the unit conversions of the plot; roundoff -> 1e-8 (sampled 1e-10 R
    # inside the shock).
    path, blast, t = sedov_snapshot(tmp_path / "sedov.hdf5", write_snapshot, n=100)
    snap = load_snapshot(path)
    radius = blast.shock_radius(t)
    v, n, temp = plot_sedov.analytic_profiles(snap, blast, np.array([radius * (1 - 1e-10), 2.9]), 1.0, 10.0)
    d_cgs = blast.shock_speed(t) * GADGET_UNITS.velocity_cm_per_s
    t2 = 2.0 * (GAMMA - 1.0) * PROTON_MASS_G * d_cgs**2 / ((GAMMA + 1.0) ** 2 * BOLTZMANN_ERG_PER_K)
    assert temp[0] == pytest.approx(t2, rel=1e-8)
    assert n[0] == pytest.approx(4.0 * 0.5, rel=1e-8) and n[1] == pytest.approx(0.5, rel=1e-12)
    assert temp[1] == pytest.approx(10.0, rel=1e-12) and v[1] == 0.0


def test_sedov_plot_refuses_t0(tmp_path, write_snapshot):
    path = write_snapshot(tmp_path / "ic.hdf5", 0.0, 6.0, np.full((2, 3), 1.0), np.zeros((2, 3)),
                          [1.0, 1.0], [1.0, 1.0], Density=[1.0, 1.0])
    with pytest.raises(SystemExit):
        plot_sedov.main([str(path), "-o", str(tmp_path / "x.png")])
