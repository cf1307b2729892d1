"""ics/make_kh.py: the Wengen KH setup and the Fig. 5 / Fig. 6 variants of Hopkins (2012)."""

from dataclasses import replace

import h5py
import numpy as np
import pytest

from ics import make_kh
from psph_tools.kh import kh_timescale


def phases(ic, setup):
    """Masks of the dense and the light phase (dense first in the arrays)."""
    dense = np.arange(ic["pos"].shape[0]) < ic["n_dense"]
    return dense, ~dense


@pytest.fixture(scope="module", params=["wengen", "fig5", "fig6"])
def variant_ic(request):
    setup = make_kh.setup_for(request.param, "ci")
    return request.param, setup, make_kh.kh_particles(setup)


def test_phases_have_their_densities_and_one_pressure(variant_ic):
    name, setup, ic = variant_ic
    dense, light = phases(ic, setup)
    lx, ly, lz = setup.box
    half = lx * 0.5 * ly * lz
    # Masses are set per phase so that N m / V is the phase density exactly (roundoff 1e-12).
    assert np.sum(ic["mass"][dense]) / half == pytest.approx(setup.rho_dense, rel=1e-12)
    assert np.sum(ic["mass"][light]) / half == pytest.approx(setup.rho_light, rel=1e-12)
    rho = np.where(dense, setup.rho_dense, setup.rho_light)
    np.testing.assert_allclose((setup.gamma - 1.0) * rho * ic["u"], setup.pressure, rtol=1e-12)
    np.testing.assert_allclose(ic["entropy"] * rho**setup.gamma, setup.pressure, rtol=1e-12)
    y = ic["pos"][:, 1]
    y1, y2 = setup.interfaces
    assert np.all((y[dense] >= y1) & (y[dense] < y2))
    assert np.all((y[light] < y1) | (y[light] >= y2))
    assert np.all(ic["pos"] >= 0.0) and np.all(ic["pos"] < setup.box)


def test_mass_ratio_and_particle_count(variant_ic):
    name, setup, ic = variant_ic
    # Equal masses (same cells, BCC vs cubic: exact) except Fig. 6's factor 4, matched to 2% by
    # whole lattice cells; the count within 10% of the preset (rounding of whole cells, ci).
    want = 4.0 if name == "fig6" else 1.0
    assert ic["mass_ratio"] == pytest.approx(want, rel=0.02 if name == "fig6" else 1e-12)
    assert ic["pos"].shape[0] == pytest.approx(setup.particles, rel=0.1)


def test_sound_speed_shear_and_seed(variant_ic):
    name, setup, ic = variant_ic
    dense, light = phases(ic, setup)
    c_light = np.sqrt(setup.gamma * (setup.gamma - 1.0) * ic["u"][light])
    np.testing.assert_allclose(c_light, setup.sound_speed_light, rtol=1e-12)
    assert np.all(ic["vel"][dense, 0] == -setup.shear) and np.all(ic["vel"][light, 0] == setup.shear)
    # The seed: |v_y| <= dv_y, reached near an interface where sin(kx) ~ 1 (lattice sampling of
    # x and of the distance to the interface: within 15% at ci spacing ~3 kpc, k = 2 pi / 128).
    vy = ic["vel"][:, 1]
    assert np.max(np.abs(vy)) <= setup.perturbation * (1.0 + 1e-12)
    assert np.max(np.abs(vy)) >= 0.85 * setup.perturbation
    assert np.all(ic["vel"][:, 2] == 0.0)


def test_fig5_and_fig6_scale_the_wengen_setup():
    w, f5, f6 = (make_kh.VARIANTS[v] for v in ("wengen", "fig5", "fig6"))
    # Hopkins (2012) Fig. 5: N, rho, c_s, P, shear, seed times 0.5, 2, 2, 8, 0.5, 0.5 (exact
    # arithmetic on the parameters, roundoff 1e-12).
    for got, want in ((f5.particles / w.particles, 0.5), (f5.rho_light / w.rho_light, 2.0),
                      (f5.rho_dense / w.rho_dense, 2.0),
                      (f5.sound_speed_light / w.sound_speed_light, 2.0), (f5.pressure / w.pressure, 8.0),
                      (f5.shear / w.shear, 0.5), (f5.perturbation / w.perturbation, 0.5)):
        assert got == pytest.approx(want, rel=1e-12)
    assert f6.contrast == 20.0 and f6.mass_ratio == 4.0 and f6.rho_light == w.rho_light
    # Wengen: c_s,2 = 8 |v_2|, rho_2 = rho_1 / 2; tau_KH = (rho1+rho2) / (k dv sqrt(rho1 rho2)).
    assert w.sound_speed_light == 8 * w.shear and w.contrast == 2.0
    k = 2.0 * np.pi / 128.0
    assert w.tau_kh == pytest.approx(3.0 / (k * 80.0 * np.sqrt(2.0)), rel=1e-12)
    assert w.tau_kh == kh_timescale(w.rho_dense, w.rho_light, 80.0, 128.0)


def test_rejects_kernels_wider_than_half_the_depth():
    with pytest.raises(ValueError, match="half the box depth"):
        make_kh.kh_particles(replace(make_kh.VARIANTS["wengen"], particles=5000))


def test_command_line_writes_the_file(tmp_path, capsys):
    out = tmp_path / "kh.hdf5"
    assert make_kh.main(["--variant", "fig6", "--size", "ci", str(out)]) == 0
    assert "tau_KH" in capsys.readouterr().out
    with h5py.File(out) as f:
        np.testing.assert_array_equal(f["Header"].attrs["BoxSize"], make_kh.BOX)
        assert f["PartType0/Coordinates"].shape[0] == f["Header"].attrs["NumPart_ThisFile"][0]
        # The default thermal state is A (two values, one per phase); --thermal u writes u.
        assert "InternalEnergy" not in f["PartType0"]
        assert np.unique(f["PartType0/Entropy"][...]).size == 2
    assert make_kh.main(["--variant", "wengen", "--size", "ci", "--thermal", "u", str(out)]) == 0
    with h5py.File(out) as f:
        assert "Entropy" not in f["PartType0"] and "InternalEnergy" in f["PartType0"]


def test_eigenmode_seed_is_a_potential_flow_with_a_divergence_free_displacement():
    # Away from the interfaces the vortex-sheet mode is a potential flow (div v = curl v = 0)
    # and its displacement is divergence-free (no density change to first order). Central
    # differences with step eps = 0.01 kpc: truncation (k eps)^2 / 6 ~ 1e-7 of k |v|, so 1e-5
    # of k |v| bounds roundoff (|v| ~ 7 km/s, eps / kpc positions ~ 1e-16 / 1e-2) and truncation.
    setup = replace(make_kh.VARIANTS["wengen"], seed="eigenmode")
    rng = np.random.default_rng(3)
    y = np.concatenate([rng.uniform(70.0, 120.0, 50), rng.uniform(5.0, 58.0, 50)])
    pos = np.stack([rng.uniform(0.0, 256.0, 100), y, np.full(100, 8.0)], axis=1)
    dense = (y > 64.0) & (y < 192.0)
    eps, k = 1e-2, 2.0 * np.pi / setup.wavelength

    def field(shift):
        moved, vel = make_kh.eigenmode_seed(setup, pos + shift, dense)
        return moved - (pos + shift), vel

    d = {a: [field(s * eps * np.eye(3)[a]) for s in (1.0, -1.0)] for a in (0, 1)}
    for which in (0, 1):  # displacement, velocity
        ddx = (d[0][0][which] - d[0][1][which]) / (2 * eps)
        ddy = (d[1][0][which] - d[1][1][which]) / (2 * eps)
        scale = k * np.max(np.abs(field(0.0)[which]))
        np.testing.assert_allclose(ddx[:, 0] + ddy[:, 1], 0.0, atol=1e-5 * scale)
        if which == 1:
            np.testing.assert_allclose(ddx[:, 1] - ddy[:, 0], 0.0, atol=1e-5 * scale)


def test_eigenmode_seed_moves_the_interface_with_the_kinematic_condition():
    # At the interface v_y = d xi / dt + U d xi / dx on both sides (Chandrasekhar 1961 eq. 101.6)
    # for xi = xi_0 cos(kx) e^{sigma t} in the frame moving at c_r: v_y = xi_0 (sigma cos kx -
    # k (U - c_r) sin kx), so v_y,dense - v_y,light = -k (U_dense - U_light) xi_0 sin kx.
    setup = replace(make_kh.VARIANTS["wengen"], seed="eigenmode")
    x = np.linspace(0.0, 256.0, 33)
    pos = np.stack([x, np.full_like(x, 64.0), np.full_like(x, 8.0)], axis=1)
    _, v_dense = make_kh.eigenmode_seed(setup, pos, np.ones(x.size, bool))
    _, v_light = make_kh.eigenmode_seed(setup, pos, np.zeros(x.size, bool))
    k, sigma = 2.0 * np.pi / setup.wavelength, 1.0 / setup.tau_kh
    xi0 = setup.perturbation / sigma
    jump = k * (-2.0 * setup.shear) * xi0 * np.sin(k * x)
    np.testing.assert_allclose(v_dense[:, 1] - v_light[:, 1], -jump, atol=1e-12 * setup.shear)
    # Both interfaces carry the same v_y pattern (in phase for the mode amplitude).
    pos[:, 1] = 192.0
    _, v_upper = make_kh.eigenmode_seed(setup, pos, np.ones(x.size, bool))
    np.testing.assert_allclose(v_upper[:, 1], v_dense[:, 1], atol=1e-12 * setup.shear)



def grid_ratio(points):
    """prod over axes of the number of distinct coordinate values, over the number of points:
    1 for a (rectangular) cubic lattice, 4 for a BCC one (two interleaved cubic lattices offset
    by half a cell on every axis: twice the distinct values per axis, twice the points)."""
    distinct = [np.unique(np.round(points[:, a], 9)).size for a in range(3)]
    return np.prod(distinct) / points.shape[0]


@pytest.mark.parametrize("layout, light_ratio", [("lattice", 1.0), ("bcc", 4.0)])
def test_layouts_put_the_light_phase_on_a_cubic_or_bcc_lattice(layout, light_ratio):
    setup = replace(make_kh.setup_for("wengen", "ci"), layout=layout)
    ic = make_kh.kh_particles(setup)
    dense, light = phases(ic, setup)
    # Exact counts of lattice planes (coordinates rounded to 1e-9 kpc, far below roundoff of
    # the cell arithmetic being ~1e-13 kpc and far above it).
    assert grid_ratio(ic["pos"][dense]) == 4.0
    assert grid_ratio(ic["pos"][light]) == light_ratio
    # Each phase has its density exactly (roundoff), at one pressure; equal masses to the
    # rounding of whole BCC cells in each phase (cells 2^(1/3) apart: measured 2e-4 at ci, 1%).
    half = 0.5 * np.prod(setup.box)
    assert np.sum(ic["mass"][dense]) / half == pytest.approx(setup.rho_dense, rel=1e-12)
    assert np.sum(ic["mass"][light]) / half == pytest.approx(setup.rho_light, rel=1e-12)
    np.testing.assert_allclose(ic["entropy"] * np.where(dense, setup.rho_dense, setup.rho_light)
                               ** setup.gamma, setup.pressure, rtol=1e-12)
    assert ic["mass_ratio"] == pytest.approx(1.0, rel=0.01 if layout == "bcc" else 1e-12)
    assert ic["pos"].shape[0] == pytest.approx(setup.particles, rel=0.1)
