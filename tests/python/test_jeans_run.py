"""Self-gravity in a periodic box (TreePM, docs/gravity.md) in the run loop: the Jeans (1902)
instability of a uniform, nearly pressureless gas.

A cubic lattice of 16^3 particles in the unit box (rho = 1, isothermal c_s = 0.1) displaced by
xi_0 sin(k x) along x, k = 2 pi, at rest; G = pi, so that 4 pi G rho = k^2. Linear theory: the
displacement grows as xi_0 cosh(gamma t) and the velocity as v_x = xi_0 gamma sinh(gamma t)
sin(k x), gamma^2 = 4 pi G rho - c_s^2 k^2 (the Jeans dispersion relation, omega^2 = c_s^2 k^2 -
4 pi G rho; Binney & Tremaine 2008, eq. 5.20). The mode's force is long-range (the mesh's; its
TSC aliasing at k d / 2 = pi / 16 is 3e-4), the pressure is 1% of gamma^2. The same run on two
MPI ranks (the gravity tree walk across ranks, docs/gravity.md) grows the mode as one rank does.
The same mode in collisionless particles (PartType1, no gas) is cold dust: gamma^2 = 4 pi G rho,
on one rank and on two (the collisionless particles decomposed, their mesh and tree forces across
the ranks).
"""
import h5py
import numpy as np
import pytest

from ics.gadget_hdf5 import write_ic
from ics.make_hernquist import write_collisionless_ic
from ics.lattice import cubic_lattice, support_radius
from psph_tools import evrard
from psph_tools.snapshot import load_snapshot

N_SIDE, XI0, SOUND_SPEED, G = 16, 0.002, 0.1, np.pi
K = 2.0 * np.pi
GROWTH = np.sqrt(4.0 * np.pi * G - (SOUND_SPEED * K) ** 2)


def displaced_lattice():
    pos = cubic_lattice(N_SIDE)
    pos[:, 0] = np.mod(pos[:, 0] + XI0 * np.sin(K * pos[:, 0]), 1.0)
    return pos


# Both runs of the mode: TreePM in the periodic unit box, G = pi, a mesh of 16^3.
MODE_PARAMS = {"PeriodicBoundariesOn": 1, "BoxSize": 1.0, "TimeMax": 0.3, "TimeBetSnapshot": 0.1,
               "SelfGravity": 1, "GravityConstantInternal": G, "PMGridSize": 16}
SOFTENING = 1.0 / (N_SIDE * 30)


def run_mode(work, run_psph, ranks, dust):
    """The mode in the isothermal gas, or (dust) in collisionless particles, on `ranks` ranks."""
    pos = displaced_lattice()
    n = pos.shape[0]
    if dust:
        write_collisionless_ic(work / "ic.hdf5", pos, np.zeros_like(pos), np.full(n, 1.0 / n), 1.0)
        kind = {"SofteningHalo": SOFTENING}
    else:
        write_ic(work / "ic.hdf5", pos, np.zeros_like(pos), 1.0 / n, SOUND_SPEED**2, 1.0,
                 h=support_radius(float(n), 32.0))
        kind = {"EquationOfState": "isothermal", "IsothermalSoundSpeed": SOUND_SPEED,
                "DesNumNgb": 32, "SofteningGas": SOFTENING}
    return run_psph(work, work / "ic.hdf5", ranks=ranks, threads=2 if ranks == 1 else 1,
                    **MODE_PARAMS, **kind)


@pytest.fixture(scope="module")
def mode_runs(tmp_path_factory, run_psph):
    """mode_runs(dust, ranks): the output folder of that run (each run once)."""
    done = {}

    def run(dust, ranks):
        if (dust, ranks) not in done:
            work = tmp_path_factory.mktemp(f"{'dust' if dust else 'jeans'}_{ranks}")
            done[dust, ranks] = run_mode(work, run_psph, ranks, dust)
        return done[dust, ranks]
    return run


@pytest.fixture(scope="module")
def jeans(mode_runs):
    return mode_runs(False, 1)


@pytest.fixture(scope="module")
def jeans_two_ranks(mode_runs):
    return mode_runs(False, 2)


def mode_amplitude(snap):
    return 2.0 * np.mean(snap.vel[:, 0] * np.sin(K * snap.pos[:, 0]))


def test_the_mode_grows_at_the_jeans_rate(jeans):
    # Linear theory is the fluid's; the particles are a lattice, whose x-planes act as sheets
    # only beyond ~ the spacing a (the field of a plane of points has corrections ~e^(-2 pi z / a),
    # felt from the neighbouring planes: O(1%) of the restoring force). Besides that, the
    # pressure (1% of gamma^2, its SPH error a fraction of that), the artificial viscosity
    # (alpha ~ 0.1 reached by the compression, a viscous acceleration ~1% of gravity's, at most),
    # the third-order term (k xi)^2 ~ 2e-3 and KDK's (gamma dt)^2 gamma t / 24 ~ 1e-3 change the
    # amplitude: within 2% of linear theory at every output.
    print("gas: steps", sorted(set(np.round(np.loadtxt(jeans / "conservation.txt")[1:, 12], 9))))
    for index in (1, 2, 3):
        snap = load_snapshot(jeans / f"snapshot_{index:03d}.hdf5")
        amplitude = mode_amplitude(snap)
        expected = XI0 * GROWTH * np.sinh(GROWTH * snap.time)
        print(f"gas: t = {snap.time:.3g}, amplitude / linear theory {amplitude / expected:.4f}")
        assert amplitude == pytest.approx(expected, rel=0.02), snap.time
        # A plane wave: no transverse motion beyond the TreePM noise on the lattice.
        assert np.sqrt(np.mean(snap.vel[:, 1:] ** 2)) < 1e-3 * expected


def test_two_ranks_grow_the_mode_as_one(jeans, jeans_two_ranks):
    # On two ranks the mesh's field is the one-rank field to roundoff (test_parallel_tree_pm) and
    # each particle's short-range force differs from the one-rank one by the sum of two tree
    # errors (test_parallel_gravity_import: rms <= 2 x 2e-3 of the force, as the walks of the
    # rank's own tree and of the other's imported part each keep to the criterion). The mode's
    # amplitude is the projection of the velocities, the time integral of the forces, on sin(k x):
    # by Cauchy-Schwarz a force difference of rms relative 4e-3 changes it by at most 4e-3 of
    # itself, whatever its pattern; the domain changes nothing else (tests/mpi: the hydro of a
    # run on several ranks is the serial one's to 1e-10). Measured: 1.4e-15, as the two ranks'
    # octrees over the periodic cube are made of the one-rank tree's octants (a Peano-Hilbert
    # half is a union of them) and the short-range walk never accepts the root: each target
    # decides on the same nodes (the open box's trees, over each rank's bounding box, differ:
    # test_evrard_run's two-rank run).
    for index in (1, 2, 3):
        one = load_snapshot(jeans / f"snapshot_{index:03d}.hdf5")
        two = load_snapshot(jeans_two_ranks / f"snapshot_{index:03d}.hdf5")
        assert two.time == one.time
        assert mode_amplitude(two) == pytest.approx(mode_amplitude(one), rel=4e-3), one.time
    # The total energy (E_pot summed over the ranks) as well conserved as on one rank: its
    # change from the start within the one-rank change plus 4e-3 (the force difference above) of
    # the work done by gravity, E_kin at these times.
    times = [0.0, 0.1, 0.2, 0.3]
    one, two = (evrard.synchronised_energies(out, times) for out in (jeans, jeans_two_ranks))
    for k in (1, 2, 3):
        drift_one = abs(one["E_tot"][k] - one["E_tot"][0])
        assert abs(two["E_tot"][k] - two["E_tot"][0]) <= drift_one + 4e-3 * one["E_kin"][k]


def dust_mode(out, index):
    """(time, mode amplitude, rms transverse velocity) of PartType1 in snapshot index."""
    with h5py.File(out / f"snapshot_{index:03d}.hdf5") as f:
        time = f["Header"].attrs["Time"]
        x, v = f["PartType1/Coordinates"][:, 0], f["PartType1/Velocities"][...]
    return time, 2.0 * np.mean(v[:, 0] * np.sin(K * x)), np.sqrt(np.mean(v[:, 1:] ** 2))


@pytest.mark.parametrize("ranks", [1, 2])
def test_cold_dust_grows_at_the_free_fall_rate(mode_runs, ranks):
    # The collisionless particles' mode (TreePM with them as sources, their own steps) against
    # linear theory without pressure, gamma = sqrt(4 pi G rho): the lattice's sheet corrections
    # (O(1%), above), the third-order term (k xi)^2 ~ 2e-3 and KDK's error on their
    # acceleration-limited steps; within 2% at every output, as for the gas. On two ranks (each
    # owning the particles of its Peano-Hilbert half) the same bound, and the amplitude within
    # 4e-3 of one rank's: the argument of test_two_ranks_grow_the_mode_as_one (mesh to roundoff,
    # the short-range force within two tree errors, Cauchy-Schwarz on the projection).
    rate = np.sqrt(4.0 * np.pi * G)
    out, one = mode_runs(True, ranks), mode_runs(True, 1)
    for index in (1, 2, 3):
        time, amplitude, transverse = dust_mode(out, index)
        expected = XI0 * rate * np.sinh(rate * time)
        print(f"dust: t = {time:.3g}, amplitude / linear theory {amplitude / expected:.4f}")
        assert amplitude == pytest.approx(expected, rel=0.02), time
        assert transverse < 1e-3 * expected
        one_time, one_amplitude, _ = dust_mode(one, index)
        assert time == one_time
        assert amplitude == pytest.approx(one_amplitude, rel=4e-3), time
        print(f"cold dust, {ranks} ranks, t = {time:.1f}: amplitude / linear theory "
              f"{amplitude / expected:.5f}, / one rank's - 1 {amplitude / one_amplitude - 1:.1e}")
