"""Collisionless particles in the run loop (docs/gravity.md, "Collisionless particles"): a pure
N-body Hernquist (1990) halo of 5000 particles (PartType1, M = a = G = 1) for 3 dynamical times
at the half-mass radius, and a mixed run of gas, halo (type 1) and star (type 4) particles; the
halo's first steps and the mixed run on several MPI ranks (docs/gravity.md, "On several ranks").

The issue's criterion at 1e4 particles over 10 dynamical times is scripts/suite hernquist's
(docs/gravity.md has its numbers); these runs take seconds.
"""
import shutil

import h5py
import numpy as np
import pytest

from conftest import continue_psph_run
from ics import make_evrard, make_hernquist
from psph_tools import evrard, gravity, hernquist
from psph_tools.conservation import load_conservation
from psph_tools.suite.hernquist import hernquist_ic_writer, hernquist_params

PARTICLES, SOFTENING, DYNAMICAL_TIMES = 5000, 0.03, 3
ETA = 0.025  # ErrTolIntAccuracy, GADGET-2's default


@pytest.fixture(scope="module")
def ic(tmp_path_factory):
    path = tmp_path_factory.mktemp("hernquist_ic") / "halo.hdf5"
    hernquist_ic_writer(PARTICLES, seed=11)(path)
    return path


# The halo's first 0.1 time units (0.019 t_dyn) with every particle on the step MaxSizeTimestep
# caps (0.01 > 2^-k; the acceleration criterion asks for at least sqrt(2 eta eps / max|a|) =
# 0.039, |a| <= G M / a^2 = 1), so that runs on any rank count take the same steps and differ
# only by their forces. Snapshots with accelerations at the start and the end.
SHORT_TIME = 0.1
SHORT_PARAMS = hernquist_params(SOFTENING, TimeMax=SHORT_TIME, TimeBetSnapshot=SHORT_TIME,
                                MaxSizeTimestep=0.01, OutputAccelerations=1)
# The tree's force error bounds (test_parallel_gravity_import, docs/gravity.md "On several
# ranks"): on one rank p99 of |a - a_direct| / |a_direct| below 1e-2 for the first, geometric
# force (ErrTolTheta 0.5) and below alpha = ErrTolForceAcc = 0.005 for the later, relative ones;
# on R ranks sqrt(R) times that (R walks whose errors have independent signs).
GEOMETRIC_BOUND, RELATIVE_BOUND = 1e-2, 0.005


@pytest.fixture(scope="module")
def short_runs(tmp_path_factory, run_psph, ic):
    """short_runs(ranks): the output folder of the short halo run on that many ranks."""
    done = {}

    def run(ranks):
        if ranks not in done:
            done[ranks] = run_psph(tmp_path_factory.mktemp(f"short{ranks}"), ic, ranks=ranks,
                                   threads=2 if ranks == 1 else 1, **SHORT_PARAMS)
        return done[ranks]
    return run


def load_accelerations(path):
    """(time, pos, vel, mass, acc) of PartType1, in ParticleIDs order."""
    with h5py.File(path) as f:
        g = f["PartType1"]
        order = np.argsort(g["ParticleIDs"][...])
        return (f["Header"].attrs["Time"],
                *(g[name][...][order] for name in ("Coordinates", "Velocities", "Masses",
                                                    "Acceleration")))


def halo_run(tmp_path_factory, run_psph, ic, name, eta, dynamical_times=DYNAMICAL_TIMES):
    params = hernquist_params(SOFTENING, dynamical_times, ErrTolIntAccuracy=eta)
    return run_psph(tmp_path_factory.mktemp(name), ic, threads=2, **params)


@pytest.fixture(scope="module")
def halo(tmp_path_factory, run_psph, ic):
    return halo_run(tmp_path_factory, run_psph, ic, "halo", ETA)


def snapshots(out):
    return sorted(out.glob("snapshot_*.hdf5"))


def test_profile_outside_three_softenings_stays_within_poisson_noise(halo):
    # At each output (every dynamical time) the counts in 12 shells from 3 eps to 10 a are a
    # multinomial sample of the equilibrium profile (psph_tools/hernquist.py): each within
    # 4 sqrt(expected), chi^2 below its 99.9% point (32.9 for 12 shells).
    edges = hernquist.profile_edges(SOFTENING, 1.0)
    limit = hernquist.chi2_limit(len(edges) - 1)
    assert len(snapshots(halo)) == DYNAMICAL_TIMES + 1
    for path in snapshots(halo):
        _, pos, _, mass, _ = hernquist.load_collisionless(path)
        s = hernquist.shell_statistics(pos, mass, edges, 1.0, 100.0)
        assert np.all(np.abs(s["z"]) < 4.0), (path.name, s["z"])
        assert s["chi2"] < limit, (path.name, s["chi2"])


def energy_drift(out):
    times = [hernquist.load_collisionless(p)[0] for p in snapshots(out)]
    return evrard.energy_drift(evrard.synchronised_energies(out, times)["E_tot"])


def test_energy_conserved_at_the_output_times(halo):
    # The total energy (kinetic, and potential of every pair once, at the output times where
    # every particle is synchronised) within 1%, the tolerance for self-gravitating runs
    # (Evrard); 3e-4 measured (docs/gravity.md). A kick or drift of the wrong length, or a
    # particle kicked with another's step, shows up as errors of order one.
    assert energy_drift(halo) < 0.01


def test_snapshot_holds_the_halo_as_parttype1(halo, ic):
    with h5py.File(snapshots(halo)[-1]) as f, h5py.File(ic) as start:
        assert "PartType0" not in f  # no gas
        header = f["Header"].attrs
        assert list(header["NumPart_Total"]) == [0, PARTICLES, 0, 0, 0, 0]
        assert list(header["NumPart_ThisFile"]) == [0, PARTICLES, 0, 0, 0, 0]
        g = f["PartType1"]
        assert set(g) == {"Coordinates", "Velocities", "Masses", "ParticleIDs", "Potential"}
        assert np.array_equal(g["ParticleIDs"][...], np.arange(1, PARTICLES + 1))  # in ID order
        assert np.array_equal(g["Masses"][...], start["PartType1/Masses"][...])
        # Unit metadata as for the gas: lengths in kpc, potentials in (km/s)^2.
        assert g["Coordinates"].attrs["CGSConversionFactor"] == pytest.approx(3.0856775814913673e21)
        assert g["Potential"].attrs["CGSConversionFactor"] == pytest.approx(1e10)
        assert b"U_L [cm]" in g["Coordinates"].attrs["VarDescription"]


def test_written_potential_is_the_log_and_the_direct_sum(halo):
    # Every particle synchronised at an output: the potential is that of the current positions,
    # so sum m phi / 2 is the log's E_pot (to roundoff), and phi is the direct sum of the
    # softened pairs within the tree's accuracy (1e-3 at ErrTolForceAcc 0.005, docs/gravity.md).
    path = snapshots(halo)[1]
    time, pos, vel, mass, phi = hernquist.load_collisionless(path)
    log = evrard.synchronised_energies(halo, [time])
    assert 0.5 * np.sum(mass * phi) == pytest.approx(log["E_pot"][0], rel=1e-12)
    assert 0.5 * np.sum(mass * np.sum(vel**2, axis=1)) == pytest.approx(log["E_kin"][0], rel=1e-12)
    exact = gravity.direct_potentials(pos, mass, SOFTENING)
    assert np.max(np.abs(phi / exact - 1.0)) < 1e-3


def test_continued_run_is_bitwise_the_uninterrupted_one(tmp_path_factory, run_psph, ic):
    # 2 dynamical times straight, and 1 then continued from its restart set to 2.
    straight = halo_run(tmp_path_factory, run_psph, ic, "straight", ETA, dynamical_times=2)
    split = halo_run(tmp_path_factory, run_psph, ic, "split", ETA, dynamical_times=1)
    t_dyn = hernquist.dynamical_time(1.0, 1.0, 1.0)
    continue_psph_run(split.parent, 1 * t_dyn, 2 * t_dyn)
    a, b = snapshots(straight)[-1], snapshots(split)[-1]
    assert a.name == b.name
    with h5py.File(a) as fa, h5py.File(b) as fb:
        for name in fa["PartType1"]:
            assert np.array_equal(fa["PartType1"][name][...], fb["PartType1"][name][...]), name
    assert (straight / "conservation.txt").read_text() == (split / "conservation.txt").read_text()


@pytest.mark.parametrize("ranks", [2, 4])
def test_several_ranks_give_the_one_rank_forces_and_orbits(short_runs, ranks):
    # Each rank owns the halo particles of its Peano-Hilbert segment; their forces are the walks
    # of the rank's own tree and of what the others sent of theirs. That is not the one-rank walk,
    # but each of the R walks keeps to the criterion: a_R within sqrt(R) B of the direct force on
    # 99% of the particles, a_1 within B on 99%, so on 98% |a_R - a_1| <= (1 + sqrt(R)) B |a|
    # (the test of the gas's walk across ranks, test_parallel_gravity_import). B: the geometric
    # bound at t = 0 (every particle's first force), the relative one at the end.
    one, many = short_runs(1), short_runs(ranks)
    factor = 1.0 + np.sqrt(ranks)
    first, last = [[load_accelerations(out / f"snapshot_{k:03d}.hdf5") for out in (one, many)]
                   for k in (0, 1)]
    for (a, b), bound in ((first, GEOMETRIC_BOUND), (last, RELATIVE_BOUND)):
        assert a[0] == b[0] and np.array_equal(a[3], b[3])  # time, masses (all particles)
        magnitude = np.linalg.norm(a[4], axis=1)
        error = np.linalg.norm(b[4] - a[4], axis=1) / magnitude
        assert np.percentile(error, 98) < factor * bound, np.percentile(error, [50, 98, 100])
        assert np.median(error) > 0.0  # another tree: not the one-rank arithmetic
        print(f"{ranks} ranks, t = {a[0]:.3g}: |a_R - a_1| / |a_1| p50 {np.median(error):.2e}, "
              f"p98 {np.percentile(error, 98):.2e} (bound {factor * bound:.2e})")
    # Both runs took the same steps (MaxSizeTimestep for all), so the orbits differ only by the
    # forces: over t the velocity by at most t max|da| and the position by t^2 / 2 max|da| (the
    # tidal feedback of the position difference is (t / t_orb)^2 < 1e-3 of it at the centre,
    # t_orb ~ 1 at r ~ eps). The force difference of each step within (1 + sqrt(R)) B_geometric
    # |a| for 98% of the particles, with |a| of the end (|da / dt| t / |a| ~ t / t_orb < 0.1):
    # asserted for 95% of them (the few steps' 2% need not be the same particles).
    t = last[0][0]
    magnitude = np.linalg.norm(last[0][4], axis=1)
    dv = np.linalg.norm(last[1][2] - last[0][2], axis=1) / (t * magnitude)
    dx = np.linalg.norm(last[1][1] - last[0][1], axis=1) / (0.5 * t * t * magnitude)
    for name, d in (("velocity", dv), ("position", dx)):
        assert np.percentile(d, 95) < factor * GEOMETRIC_BOUND, (name, np.percentile(d, [50, 95]))
        print(f"{ranks} ranks: {name} difference / its bound's scale p50 {np.median(d):.2e}, "
              f"p95 {np.percentile(d, 95):.2e} (bound {factor * GEOMETRIC_BOUND:.2e})")


@pytest.mark.parametrize("ranks", [2, 4])
def test_several_ranks_conserve_energy_and_momentum_as_one(short_runs, ranks):
    # E_pot = sum m phi / 2 over the ranks: each phi within sqrt(R) 1e-3 of the direct sum (one
    # rank: 1e-3, test_written_potential_is_the_log_and_the_direct_sum), so E_tot within
    # (1 + sqrt(R)) 1e-3 |E_pot| of one rank's at both output times (E_kin differs far less: the
    # velocities by ~1e-2 |a| t above). The momentum: a tree force is not antisymmetric, and
    # |sum m a| stays below the force error's p90 times sum m |a| (test_gravity_tree; on R ranks
    # sqrt(R) times the bound), so |P(t) - P(0)| <= sqrt(R) B t sum m |a|.
    one, many = short_runs(1), short_runs(ranks)
    times = [0.0, SHORT_TIME]
    e1, er = (evrard.synchronised_energies(out, times) for out in (one, many))
    for k in range(2):
        difference = abs(er["E_tot"][k] - e1["E_tot"][k]) / abs(e1["E_pot"][k])
        assert difference <= (1.0 + np.sqrt(ranks)) * 1e-3
        print(f"{ranks} ranks, t = {times[k]}: |E_R - E_1| / |E_pot| {difference:.2e}")
    _, _, _, mass, acc = load_accelerations(many / "snapshot_001.hdf5")
    force_sum = np.sum(mass * np.linalg.norm(acc, axis=1))
    limit = np.sqrt(ranks) * GEOMETRIC_BOUND * SHORT_TIME * force_sum
    log = load_conservation(many / "conservation.txt")
    momentum = np.stack([log[c] for c in ("px", "py", "pz")], axis=1)
    change = np.max(np.linalg.norm(momentum - momentum[0], axis=1))
    assert change <= limit
    print(f"{ranks} ranks: |P(t) - P(0)| {change:.2e} (bound {limit:.2e})")


def test_several_ranks_write_every_particle_once(short_runs):
    # The snapshot gathers the collisionless rows of all four ranks in ParticleIDs order.
    with h5py.File(short_runs(4) / "snapshot_001.hdf5") as f:
        assert list(f["Header"].attrs["NumPart_Total"]) == [0, PARTICLES, 0, 0, 0, 0]
        assert np.array_equal(f["PartType1/ParticleIDs"][...], np.arange(1, PARTICLES + 1))


@pytest.fixture(scope="module")
def mixed_ic(tmp_path_factory):
    """An Evrard gas sphere (M = R = 1, 1000 particles) inside a Hernquist halo (M = 1, a = 1,
    1000 particles, type 1) with 200 star particles (type 4, MassTable[4]) on halo orbits."""
    gas = make_evrard.evrard_sphere(1000)
    halo = make_hernquist.hernquist_halo(1200, 1.0, 1.0, 20.0, 1.0, seed=5)
    centre = 0.5 * gas["box"]
    path = tmp_path_factory.mktemp("mixed_ic") / "mixed.hdf5"
    from ics.gadget_hdf5 import write_ic
    write_ic(path, gas["pos"], gas["vel"], gas["mass"], gas["u"], gas["box"])
    n_gas = len(gas["mass"])
    with h5py.File(path, "a") as f:
        header = f["Header"].attrs
        counts = np.array([n_gas, 1000, 0, 0, 200, 0])
        header["NumPart_ThisFile"] = counts.astype(np.int32)
        header["NumPart_Total"] = counts.astype(np.uint32)
        header["MassTable"] = np.array([0, 0, 0, 0, halo["mass"][0], 0])
        for k, rows in ((1, slice(0, 1000)), (4, slice(1000, 1200))):
            g = f.create_group(f"PartType{k}")
            g["ParticleIDs"] = np.arange(rows.start, rows.stop, dtype=np.uint64) + n_gas + 1
            g["Coordinates"] = halo["pos"][rows] + centre
            g["Velocities"] = halo["vel"][rows]
            if k == 1:
                g["Masses"] = halo["mass"][rows]
    return path, n_gas


def mixed_run(tmp_path_factory, run_psph, ic, name, time_max, ranks=1):
    return run_psph(tmp_path_factory.mktemp(name), ic, ranks=ranks,
                    threads=2 if ranks == 1 else 1, TimeBegin=0.0,
                    TimeMax=time_max, TimeBetSnapshot=0.1, PeriodicBoundariesOn=0, SelfGravity=1,
                    GravityConstantInternal=1.0, SofteningGas=0.02, SofteningHalo=0.05,
                    SofteningStars=0.03)


@pytest.mark.parametrize("ranks", [1, 2])
def test_gas_and_collisionless_feel_each_other(tmp_path_factory, run_psph, mixed_ic, ranks):
    # On two ranks the gas, halo and stars are decomposed together (one Peano-Hilbert cut on
    # their joint cost) and each walk is two walks' sum: the potentials within sqrt(2) 1e-3 of
    # the direct sum (test_evrard_run's two-rank bound) and the energy drift within the same
    # 2e-3 (the tree's part of it sqrt(2) larger, docs/gravity.md "On several ranks").
    ic, n_gas = mixed_ic
    out = mixed_run(tmp_path_factory, run_psph, ic, f"mixed{ranks}", 0.2, ranks)
    with h5py.File(snapshots(out)[-1]) as f:
        assert list(f["Header"].attrs["NumPart_Total"]) == [n_gas, 1000, 0, 0, 200, 0]
        groups = [f[f"PartType{k}"] for k in (0, 1, 4)]
        pos = np.concatenate([g["Coordinates"][...] for g in groups])
        mass = np.concatenate([g["Masses"][...] for g in groups])
        phi = np.concatenate([g["Potential"][...] for g in groups])
    eps = np.repeat([0.02, 0.05, 0.03], [n_gas, 1000, 200])
    # One tree over all three types, each softened by its own eps (pairs by the larger): every
    # potential within the tree's 1e-3 of the direct sum over all particles.
    exact = gravity.direct_potentials(pos, mass, eps)
    error = np.max(np.abs(phi / exact - 1.0))
    assert error < np.sqrt(ranks) * 1e-3
    assert np.all(mass[n_gas + 1000:] == pytest.approx(1.0 * 400 / 441 / 1200))  # MassTable[4]
    # Energy (kinetic of both, thermal, potential of all pairs) at the output times, within the
    # 2e-3 of the Evrard run of test_evrard_run.py before its bounce.
    times = [0.0, 0.1, 0.2]
    e = evrard.synchronised_energies(out, times)["E_tot"]
    assert evrard.energy_drift(e) < 2e-3
    print(f"mixed run, {ranks} ranks: potential max error {error:.2e}, energy drift "
          f"{evrard.energy_drift(e):.2e}")


def test_open_box_without_box_size_spans_the_particles_of_every_rank(tmp_path_factory, run_psph,
                                                                    mixed_ic):
    # Without BoxSize (header 0: absent, as GADGET writes it for open boundaries) the box is the
    # particles' extent; on two ranks each holds a share of the collisionless particles (the gas,
    # without smoothing lengths, is read whole), so the extent is reduced over the ranks: the
    # snapshot's BoxSize is the one-rank one and that of all particles of the file.
    ic, _ = mixed_ic
    path = tmp_path_factory.mktemp("no_box") / "mixed.hdf5"
    shutil.copy(ic, path)
    with h5py.File(path, "a") as f:
        f["Header"].attrs["BoxSize"] = 0.0
        pos = np.concatenate([f[f"PartType{k}/Coordinates"][...] for k in (0, 1, 4)])
    extent = np.ptp(pos, axis=0)
    for ranks in (1, 2):
        out = mixed_run(tmp_path_factory, run_psph, path, f"no_box{ranks}", 0.01, ranks)
        with h5py.File(snapshots(out)[0]) as f:
            assert np.array_equal(f["Header"].attrs["BoxSize"], extent), ranks


def test_continued_mixed_run_is_bitwise_the_uninterrupted_one(tmp_path_factory, run_psph,
                                                              mixed_ic):
    # Gas, halo and stars to 0.2 straight, and to 0.1 then continued to 0.2: every dataset of
    # every type and the conservation log the same bytes.
    ic, _ = mixed_ic
    straight = mixed_run(tmp_path_factory, run_psph, ic, "mixed_straight", 0.2)
    split = mixed_run(tmp_path_factory, run_psph, ic, "mixed_split", 0.1)
    continue_psph_run(split.parent, 0.1, 0.2)
    with h5py.File(snapshots(straight)[-1]) as fa, h5py.File(snapshots(split)[-1]) as fb:
        for group in ("PartType0", "PartType1", "PartType4"):
            for name in fa[group]:
                assert np.array_equal(fa[group][name][...], fb[group][name][...]), (group, name)
    assert (straight / "conservation.txt").read_text() == (split / "conservation.txt").read_text()


def test_bad_collisionless_input_is_refused(tmp_path, ic):
    import subprocess

    from conftest import psph_binary

    from psph_tools.mpirun import mpirun_command

    def refused(extra, periodic=0, ranks=1):
        param = tmp_path / "bad.param"
        lines = [f"InitCondFile {ic}", f"OutputDir {tmp_path / 'out'}", "TimeMax 1",
                 f"PeriodicBoundariesOn {periodic}", *extra]
        param.write_text("\n".join(lines) + "\n")
        cmd = mpirun_command(ranks, [str(psph_binary()), str(param)], direct_single_rank=True)
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
        errors = [line for line in r.stderr.splitlines() if line.startswith("psph:")]
        assert r.returncode != 0 and not (tmp_path / "out").exists()
        if ranks == 1:  # (mpirun adds lines of its own)
            assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1, r.stderr
        assert len(errors) == 1, r.stderr
        return errors[0]

    assert "SofteningHalo: required with SelfGravity 1" in refused(["SelfGravity 1",
                                                                   "SofteningGas 0.1"])
    assert "feel gravity only: set SelfGravity 1" in refused([])
    # In a periodic box (allowed, test_jeans_run's cold dust) every particle must lie in it.
    outside = refused(["SelfGravity 1", "SofteningHalo 0.1", "PMGridSize 16", "BoxSize 1"],
                      periodic=1)
    assert "/PartType1/Coordinates: particle ID" in outside and "outside the periodic box" in outside
    # On two ranks (each reads a share of PartType1) the refusals are the same lines, the
    # particle counts those of the whole file.
    assert f"the ICs hold {PARTICLES} particles of type 1" in refused(
        ["SelfGravity 1", "SofteningGas 0.1"], ranks=2)
    outside = refused(["SelfGravity 1", "SofteningHalo 0.1", "PMGridSize 16", "BoxSize 1"],
                      periodic=1, ranks=2)
    assert "/PartType1/Coordinates: particle ID" in outside
    assert "outside the periodic box" in outside
