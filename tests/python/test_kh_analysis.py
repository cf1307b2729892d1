"""psph_tools.kh (linear growth rate, McNally mode amplitude, fitted growth), psph_tools.mixing
(colour-mixing fraction) on synthetic particle sets with known answers, and the KH suite's
colour of a seeded IC."""

from dataclasses import replace

import h5py
import numpy as np
import pytest

from psph_tools.kh import (fit_growth_rate, interface_distance, kh_growth_rate, kh_timescale, mode_amplitude,
                           seeded_mode_amplitude)
from psph_tools.mixing import crossings, mixed_fraction, overturned_fraction

L = 256.0
WAVELENGTH = 128.0
INTERFACES = (64.0, 192.0)


def kh_lattice(n=64, layers=2):
    """A cell-centred n x n x layers lattice over 256 x 256 x 16 with unit volumes."""
    axis = (np.arange(n) + 0.5) * L / n
    z = (np.arange(layers) + 0.5) * 16.0 / layers
    pos = np.stack(np.meshgrid(axis, axis, z, indexing="ij"), -1).reshape(-1, 3)
    return pos, np.ones(pos.shape[0])


def test_growth_rate_formula():
    # Equal densities: sigma = k dv / 2; rho_2 = rho_1 / 2: sigma = k dv sqrt(1/2) / (3/2).
    k = 2.0 * np.pi / WAVELENGTH
    assert kh_growth_rate(1.0, 1.0, 80.0, WAVELENGTH) == pytest.approx(k * 40.0, rel=1e-15)
    want = k * 80.0 * np.sqrt(2.0) / 3.0
    assert kh_growth_rate(2.0, 1.0, -80.0, WAVELENGTH) == pytest.approx(want, rel=1e-15)
    assert kh_timescale(2.0, 1.0, 80.0, WAVELENGTH) * kh_growth_rate(2.0, 1.0, 80.0, WAVELENGTH) == 1.0


def seed_shape(pos):
    """exp(-k d), d the distance to the nearest interface: the y-profile of the seeded mode."""
    return np.exp(-2.0 * np.pi / WAVELENGTH * interface_distance(pos[:, 1], INTERFACES, L))


@pytest.mark.parametrize("phase", [0.0, 0.7, 2.5])
def test_mode_amplitude_of_the_seed_shape_is_its_amplitude(phase):
    # v_y = A sin(k x + phase) exp(-k d): M = A. On a lattice with whole wavelengths along x the
    # discrete sums of sin^2, cos^2 and sin cos over each row are exact and the y-profile cancels
    # between numerator and denominator, so only roundoff remains.
    pos, volume = kh_lattice()
    vel = np.zeros_like(pos)
    vel[:, 1] = 3.0 * np.sin(2.0 * np.pi * pos[:, 0] / WAVELENGTH + phase) * seed_shape(pos)
    assert mode_amplitude(pos, vel, volume, WAVELENGTH, INTERFACES, L) == pytest.approx(3.0, rel=1e-12)
    # Another wavelength is orthogonal: it does not show in the lambda = 128 measure.
    vel[:, 1] = np.sin(2.0 * np.pi * pos[:, 0] / 64.0) * seed_shape(pos)
    assert mode_amplitude(pos, vel, volume, WAVELENGTH, INTERFACES, L) < 1e-12


def test_mode_amplitude_of_a_y_independent_mode():
    # v_y = A sin(kx) uniform in y: M = A sum e V / sum e^2 V = A / R, R = (1 - e^{-2 pi}) /
    # (2 (1 - e^{-pi})) in the continuum (d up to L/4, k L/4 = pi). The midpoint rule on rows dy
    # apart underestimates sum e^{-akd} by (a k dy)^2 / 24, so 1/R is off by (k dy)^2 / 8:
    # 3e-4 for 256 rows (k dy = 0.049).
    pos, volume = kh_lattice(n=256)
    vel = np.zeros_like(pos)
    vel[:, 1] = 2.0 * np.sin(2.0 * np.pi * pos[:, 0] / WAVELENGTH)
    r = (1.0 - np.exp(-2.0 * np.pi)) / (2.0 * (1.0 - np.exp(-np.pi)))
    assert mode_amplitude(pos, vel, volume, WAVELENGTH, INTERFACES, L) == pytest.approx(2.0 / r, rel=5e-4)


@pytest.mark.parametrize("contrast", [1.0, 2.0, 20.0])
def test_seeded_curve_is_what_mode_amplitude_measures_on_the_linear_wengen_solution(contrast):
    # The linear vortex-sheet solution started by a v_y seed with a flat interface: on side j
    # v_y = Re[(cosh(s) + i beta_j sinh(s)) e^{i(kx - k c_r t)}] e^{-kd}, s = t / tau, beta_j =
    # k (U_j - c_r) / sigma, dense phase (U = -40) between the interfaces. mode_amplitude on it,
    # relative to t = 0, must be seeded_mode_amplitude (the two sides' equal weights): to the
    # lattice's sampling of the sides' weights, ~1e-3 at 64 cells across.
    pos, vol = kh_lattice()
    dense = (pos[:, 1] >= INTERFACES[0]) & (pos[:, 1] < INTERFACES[1])
    u = np.where(dense, -40.0, 40.0)
    c_r = (contrast * -40.0 + 40.0) / (contrast + 1.0)
    k = 2.0 * np.pi / WAVELENGTH
    sigma = kh_growth_rate(contrast, 1.0, 80.0, WAVELENGTH)
    beta = k * (u - c_r) / sigma
    measured = []
    for s in (0.0, 0.5, 1.0, 2.0):
        phase = np.exp(1j * (k * pos[:, 0] - k * c_r * s / sigma))
        vel = np.zeros_like(pos)
        vel[:, 1] = np.real((np.cosh(s) + 1j * beta * np.sinh(s)) * phase) * seed_shape(pos)
        measured.append(mode_amplitude(pos, vel, vol, WAVELENGTH, INTERFACES, L))
    want = seeded_mode_amplitude(np.array([0.0, 0.5, 1.0, 2.0]), "wengen", contrast, 1.0)
    assert np.array(measured) / measured[0] == pytest.approx(want, rel=2e-3)


def test_seeded_curves_of_the_two_seeds():
    t = np.linspace(0.0, 3.0, 31)
    assert seeded_mode_amplitude(t, "eigenmode", 2.0, 1.0) == pytest.approx(np.exp(t), rel=1e-15)
    # Equal densities: no pattern speed, M ~ cosh; late, half the growing mode's e^t times
    # sqrt(1 + B^2), B = (sqrt(2) - sqrt(1/2)) / 2 for contrast 2.
    assert seeded_mode_amplitude(t, "wengen", 1.0, 1.0) == pytest.approx(np.cosh(t), rel=1e-15)
    late = seeded_mode_amplitude(20.0, "wengen", 2.0, 1.0) / np.exp(20.0)
    assert late == pytest.approx(0.5 * np.sqrt(1.0 + (np.sqrt(2.0) - np.sqrt(0.5)) ** 2 / 4.0), rel=1e-12)
    with pytest.raises(ValueError, match="seed 'glass'"):
        seeded_mode_amplitude(t, "glass", 2.0, 1.0)


def test_interface_distance_is_periodic():
    d = interface_distance(np.array([0.0, 64.0, 100.0, 250.0]), INTERFACES, L)
    np.testing.assert_allclose(d, [64.0, 0.0, 36.0, 58.0])


def test_fit_growth_rate_recovers_an_exponential():
    t = np.linspace(0.0, 3.0, 31)
    m = 0.3 * np.exp(1.7 * t)
    m[t > 2.0] = 5.0  # saturation outside the window must not matter
    rate, error = fit_growth_rate(t, m, (0.5, 1.5))
    assert rate == pytest.approx(1.7, rel=1e-10) and error < 1e-10
    assert np.isnan(fit_growth_rate(t, m, (0.51, 0.62))[0])  # two points: no error estimate


def test_fit_growth_rate_error_matches_the_scatter_of_noisy_fits():
    # ln M = 1.7 t + Gaussian noise of 0.05 on 11 points: the standard error of the slope is
    # sigma / sqrt(sum (t - mean)^2) = 0.05 / sqrt(1.1). Over 2000 noisy series the spread of
    # the fitted slopes must be that (sampling error of a standard deviation 1/sqrt(2 * 2000) =
    # 1.6%: 5% is 3 sigma), and so must the root mean square of the reported errors (s^2 is
    # unbiased; its relative variance 2 / (n - 2) = 2/9 gives 1.1% for the mean of 2000 and
    # half that for its root: 2% is over 3 sigma).
    rng = np.random.default_rng(7)
    t = np.linspace(0.5, 1.5, 11)
    fits = np.array([fit_growth_rate(t, np.exp(1.7 * t + rng.normal(0.0, 0.05, t.size)), (0.5, 1.5))
                     for _ in range(2000)])
    expected = 0.05 / np.sqrt(np.sum((t - t.mean()) ** 2))
    assert np.std(fits[:, 0]) == pytest.approx(expected, rel=0.05)
    assert np.sqrt(np.mean(fits[:, 1] ** 2)) == pytest.approx(expected, rel=0.02)


def cubic_block(nx=16, n=8):
    """Unit-spacing cubic lattice in a periodic (nx, n, n) box."""
    axes = [np.arange(k) + 0.5 for k in (nx, n, n)]
    return np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, 3), (nx, n, n)


def test_mixing_of_two_slabs_counts_the_planes_within_reach():
    # Colour 1 for x < 8 in a periodic 16-plane lattice: two interfaces (x = 8 and x = 0 = 16).
    # The 32 nearest neighbours of a cubic lattice are the shells out to distance 2 (6 + 12 + 8
    # + 6 points), so 2 planes on each side of each interface are mixed: 8 / 16. With 26
    # neighbours (out to sqrt(3)) only the planes next to an interface: 4 / 16. Exact counts.
    pos, box = cubic_block()
    colour = pos[:, 0] < 8.0
    assert mixed_fraction(pos, colour, box, num_ngb=32) == 0.5
    assert mixed_fraction(pos, colour, box, num_ngb=26) == 0.25
    # Without periodicity only the x = 8 interface remains: 4 / 16 planes at 32 neighbours.
    assert mixed_fraction(pos, colour, None, num_ngb=32) == 0.25


def test_random_colours_are_fully_mixed():
    # Each particle's 32 neighbours all share its colour with probability 2^-32: fraction 1.
    pos, box = cubic_block()
    colour = np.random.default_rng(0).integers(0, 2, pos.shape[0])
    assert mixed_fraction(pos, colour, box) == 1.0


def test_crossings_need_a_full_change_of_phase():
    # Hysteresis: 0 -> 1 -> 0 is two crossings; a lone 0.5 or 0.6 cell is none; NaN is skipped.
    assert crossings([0.0, 0.1, 0.9, 1.0, 0.0]) == 2
    assert crossings([0.0, 0.5, 0.6, 0.0, np.nan, 0.1]) == 0
    assert crossings([1.0, np.nan, 0.0]) == 1


def test_overturned_fraction_of_flat_and_folded_interfaces():
    # Colour 1 below y = 64 on a 1-spaced lattice of 256 x 256 x 2: every column crosses the
    # interface once (flat: 0). A tongue of colour 1 at 70 <= y < 80 over 0 <= x < 64 folds the
    # interface over a quarter of the columns: they cross it three times (exact counts).
    axis = np.arange(256) + 0.5
    pos = np.stack(np.meshgrid(axis, axis, [0.5, 1.5], indexing="ij"), -1).reshape(-1, 3)
    box = (256.0, 256.0, 2.0)
    flat = pos[:, 1] < 64.0
    assert overturned_fraction(pos, flat, box, 4.0, (64.0,)) == 0.0
    tongue = (pos[:, 1] >= 70.0) & (pos[:, 1] < 80.0) & (pos[:, 0] < 64.0)
    assert overturned_fraction(pos, flat | tongue, box, 4.0, (64.0,)) == 0.25


def test_dense_ids_are_the_dense_phase_of_a_displaced_ic(tmp_path):
    # The Fig. 6 IC at ci with the eigenmode seed: its displacement (xi_0 = dv_y tau_KH = 4.8 kpc,
    # several particle layers) carries particles across the interface planes, so a colour from
    # the positions is wrong there. The dense particles are the 4x more massive ones, which
    # dense_ids must return from the IC's A alone, all of them and no others.
    from ics import make_kh
    from psph_tools.suite import kh

    setup = replace(make_kh.setup_for("fig6", "ci"), layout="bcc", seed="eigenmode")
    kh.kh_ic_writer(setup, 32, "pressure-entropy")(tmp_path / "ic.hdf5")
    with h5py.File(tmp_path / "ic.hdf5") as f:
        mass, ids = f["PartType0/Masses"][...], f["PartType0/ParticleIDs"][...]
        y = f["PartType0/Coordinates"][:, 1]
    heavy = np.sort(ids[mass > 2.0 * mass.min()])
    np.testing.assert_array_equal(np.sort(kh.dense_ids(tmp_path / "ic.hdf5")), heavy)
    y1, y2 = setup.interfaces
    assert not np.array_equal(np.sort(ids[(y >= y1) & (y < y2)]), heavy)  # positions would not do
