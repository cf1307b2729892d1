"""TreePM's split integration (docs/gravity.md, "Time integration"): the mesh's long-range force
on the PM step only, with its own kicks, the short-range steps nested inside it.

The periodic Jeans mode of test_jeans_run.py as cold dust (16^3 lattice, rho = 1, G = pi,
4 pi G rho = k^2, xi_0 = 0.002, at rest), its particles alternately of type 1 (eps = 1/480) and
type 2 (eps = 1/48000): on the lattice (spacing 1/16) both are Newtonian, so they feel the same
forces, but eq. 34 gives type 2 steps 10^(1/2) ~ 3x shorter: they take 2-8 short-range steps per
PM step (the PM step: the growth criterion sqrt(2 eta / (4 pi G rho)) = 0.036, bin 0.025), type 1
one. Linear theory: v_x = xi_0 gamma sinh(gamma t) sin(k x), gamma = sqrt(4 pi G rho).
"""
import random
import signal

import h5py
import numpy as np
import pytest

from psph_tools import evrard
from test_restart import interrupt, restart, set_attrs, start, write_params

N_SIDE, XI0, G = 16, 0.002, np.pi
K = 2.0 * np.pi
RATE = np.sqrt(4.0 * np.pi * G)
PM_STEP = 0.025  # the growth criterion's 0.0356 rounded down to the timeline (0.1 / 4)
FINEST = 0.1 / 32  # the bin of MaxSizeTimestep 0.0032: every particle on every PM step
TIMES = (0.1, 0.2, 0.3)
PARAMS = {"PeriodicBoundariesOn": 1, "BoxSize": 1.0, "TimeMax": 0.3, "TimeBetSnapshot": 0.1,
          "SelfGravity": 1, "GravityConstantInternal": G, "SofteningHalo": 1.0 / (N_SIDE * 30),
          "SofteningDisk": 1.0 / (N_SIDE * 3000), "PMGridSize": 16}


def write_two_type_dust(path):
    """The displaced lattice, (i + j + k) even as PartType1, odd as PartType2, masses 1 / N."""
    index = np.indices((N_SIDE,) * 3).reshape(3, -1).T
    pos = (index + 0.5) / N_SIDE
    pos[:, 0] = np.mod(pos[:, 0] + XI0 * np.sin(K * pos[:, 0]), 1.0)
    odd = index.sum(axis=1) % 2 == 1
    n = pos.shape[0]
    counts = np.array([0, n - odd.sum(), odd.sum(), 0, 0, 0])
    with h5py.File(path, "w") as f:
        h = f.create_group("Header").attrs
        h["NumPart_ThisFile"] = counts.astype(np.int32)
        h["NumPart_Total"] = counts.astype(np.uint32)
        h["NumPart_Total_HighWord"] = np.zeros(6, dtype=np.uint32)
        h["MassTable"] = np.zeros(6)
        h["Time"], h["Redshift"], h["BoxSize"] = 0.0, 0.0, 1.0
        h["NumFilesPerSnapshot"] = np.int32(1)
        h["Flag_Entropy_ICs"] = np.zeros(6, dtype=np.uint32)
        h["Flag_DoublePrecision"] = np.int32(1)
        first = 1
        for k, rows in ((1, ~odd), (2, odd)):
            g = f.create_group(f"PartType{k}")
            g["ParticleIDs"] = np.arange(first, first + rows.sum(), dtype=np.uint64)
            g["Coordinates"] = pos[rows]
            g["Velocities"] = np.zeros((rows.sum(), 3))
            g["Masses"] = np.full(rows.sum(), 1.0 / n)
            first += rows.sum()
    return path


@pytest.fixture(scope="module")
def dust_ic(tmp_path_factory):
    return write_two_type_dust(tmp_path_factory.mktemp("dust_ic") / "ic.hdf5")


@pytest.fixture(scope="module")
def split(tmp_path_factory, dust_ic, run_psph):
    """Adaptive short-range steps inside the PM steps."""
    return run_psph(tmp_path_factory.mktemp("split"), dust_ic, **PARAMS)  # one thread: bitwise


@pytest.fixture(scope="module")
def fine(tmp_path_factory, dust_ic, run_psph):
    """Every particle on the PM step, which MaxSizeTimestep makes the finest bin of the split run."""
    return run_psph(tmp_path_factory.mktemp("fine"), dust_ic, threads=2, MaxSizeTimestep=0.0032,
                    **PARAMS)


def mode_amplitude(out, index):
    with h5py.File(out / f"snapshot_{index:03d}.hdf5") as f:
        time = f["Header"].attrs["Time"]
        x = np.concatenate([f[g]["Coordinates"][:, 0] for g in ("PartType1", "PartType2")])
        v = np.concatenate([f[g]["Velocities"][:, 0] for g in ("PartType1", "PartType2")])
    return time, 2.0 * np.mean(v * np.sin(K * x))


def progress(out):
    """(active particles of each step, mesh evaluations) from psph's standard output."""
    text = (out.parent / "psph.out").read_text().splitlines()
    active = [int(line.split()[line.split().index("active") + 1])
              for line in text if line.startswith("step")]
    summary = next(line for line in text if line.startswith("gravity:"))
    return active, int(summary.rsplit("mesh evaluations", 1)[1])


def kdk_mode(dt, t):
    """The KDK leapfrog's velocity and energy error for the linear mode x'' = gamma^2 x from rest
    over steps dt, at time t: (v_n / v_exact - 1, (E_n - E_0) / E_kin,n)."""
    x, v = XI0, 0.0
    for _ in range(round(t / dt)):
        v += RATE**2 * x * dt / 2
        x += v * dt
        v += RATE**2 * x * dt / 2
    exact = XI0 * RATE * np.sinh(RATE * t)
    energy = (v * v - RATE**2 * (x * x - XI0 * XI0)) / 2
    return v / exact - 1.0, energy / (v * v / 2)


def test_mesh_is_evaluated_only_at_the_pm_steps(split, fine):
    # Every particle is active at a PM step's end (its bin nests in it) and only there in this
    # run, as type 1 takes the PM step itself: the mesh runs once at the start and then at the
    # steps with all 4096 particles active, 0.3 / 0.025 = 12 of them, while type 2's steps in
    # between (half the particles) walk the tree alone.
    active, meshes = progress(split)
    n = N_SIDE**3
    print(f"split run: {len(active)} steps, {active.count(n)} with every particle active, "
          f"{meshes} mesh evaluations, {sum(active)} particle updates")
    assert active.count(n) == round(0.3 / PM_STEP)
    assert meshes == 1 + active.count(n)
    assert all(count < n for count in active if count != n) and len(active) > 2 * active.count(n)
    # With every particle on every step, a mesh at every step.
    active, meshes = progress(fine)
    assert set(active) == {n} and meshes == 1 + len(active) == 1 + round(0.3 / FINEST)


def test_split_steps_grow_the_mode_as_every_particle_on_the_pm_step(split, fine):
    # The split run's coarsest steps are the PM step (its long-range kicks and type 1's), so its
    # error is at most that of KDK with dt = 0.025 on the mode, the fine run's that with 0.1 / 32
    # (kdk_mode: 1.9e-3 and 3e-5 at t = 0.1). Their trees' errors differ at most by twice the
    # 2e-3 rms relative force error of TreePM at the defaults (Minkowski), which changes the
    # amplitude by at most as much of itself (Cauchy-Schwarz, test_jeans_run's argument). An
    # error in the kicks (the long-range field kicked twice, or half a step too little) would
    # change it by O(gamma dt) = 16%.
    for index, time in enumerate(TIMES, start=1):
        t, coarse = mode_amplitude(split, index)
        assert t == pytest.approx(time)
        _, reference = mode_amplitude(fine, index)
        bound = abs(kdk_mode(PM_STEP, time)[0]) + abs(kdk_mode(FINEST, time)[0]) + 4e-3
        print(f"t = {time}: amplitude split / fine - 1 = {coarse / reference - 1:.3e} (bound "
              f"{bound:.3e}), split / linear theory - 1 = "
              f"{coarse / (XI0 * RATE * np.sinh(RATE * time)) - 1:.3e}")
        assert coarse == pytest.approx(reference, rel=bound), time
        # And linear theory within test_jeans_run's 2% (lattice sheets, (k xi)^2, KDK).
        assert coarse == pytest.approx(XI0 * RATE * np.sinh(RATE * time), rel=0.02), time


def test_energy_error_is_second_order_in_the_pm_step(split, fine):
    # KDK conserves a shadow energy: on the mode, E_n - E_0 = (gamma dt)^2 / 4 E_kin,n at the
    # sync points (kdk_mode: 6.1e-3 of E_kin for dt = 0.025, 1e-4 for 0.1 / 32), second order in
    # the step. The force itself is not quite conservative: as the lattice moves, whole shells of
    # pairs cross the cut-off r_cut, where the short-range potential is cut at erfc(2.25) = 1.5e-3
    # of Newton's, and tree nodes open differently, so E_tot jumps (by ~1e-4 of E_pot, ~0.1-0.2
    # E_kin here) at the same positions in both runs. Their difference is the integrator's:
    # within the tree's part, at most its rms relative force error (2e-3) times the work of
    # gravity, E_kin (Cauchy-Schwarz; a and v share the mode's pattern), of the shadow-energy
    # difference. The output times are PM steps' ends, where E_pot is the whole TreePM potential
    # of the current positions.
    times = [0.0, *TIMES]
    coarse, reference = (evrard.synchronised_energies(out, times) for out in (split, fine))
    for k, time in enumerate(TIMES, start=1):
        change = (coarse["E_tot"][k] - coarse["E_tot"][0]) - (
            reference["E_tot"][k] - reference["E_tot"][0])
        expected = kdk_mode(PM_STEP, time)[1] - kdk_mode(FINEST, time)[1]
        print(f"t = {time}: (dE_split - dE_fine) / E_kin = {change / coarse['E_kin'][k]:.3e}, "
              f"KDK's {expected:.3e}; dE_split / E_kin = "
              f"{(coarse['E_tot'][k] - coarse['E_tot'][0]) / coarse['E_kin'][k]:.3e}")
        assert change / coarse["E_kin"][k] == pytest.approx(expected, abs=2e-3), time


def group_data(path):
    """Every dataset of every PartType group, rows sorted by ParticleIDs."""
    data = {}
    with h5py.File(path) as f:
        for name in (g for g in f if g.startswith("PartType")):
            order = np.argsort(f[name]["ParticleIDs"][...])
            data |= {(name, k): v[...][order] for k, v in f[name].items()}
    return data


def test_sigkill_inside_a_pm_step_then_restart_is_bitwise(tmp_path, dust_ic, split):
    # Sets every 5 steps; killed 1-4 steps after a set written inside a PM step (a step of type
    # 2 alone), so the set carries the open PM step, acc_pm and potential_pm, and the run
    # continued from it must be the uninterrupted one bit for bit.
    seed = random.randrange(1 << 30)
    rng = random.Random(seed)
    active = progress(split)[0]
    inside = [k for k in range(5, len(active) - 4, 5) if active[k - 1] != N_SIDE**3]
    saved = rng.choice(inside)
    kill_step = saved + rng.randrange(1, 5)
    context = f"seed {seed}, set of step {saved}, SIGKILL after step {kill_step}"
    param_file = write_params(tmp_path, dust_ic, PARAMS, RestartEveryNSteps=5)
    status, _ = interrupt(start(param_file), kill_step, signal.SIGKILL)
    assert status == -signal.SIGKILL, context
    out = tmp_path / "out"
    attrs = set_attrs(out)
    assert attrs["Step"] == saved, context
    assert attrs["PMStepBegin"] < attrs["TimelineTick"] < attrs["PMStepEnd"], context
    restart(param_file)
    for index in range(len(TIMES) + 1):
        name = f"snapshot_{index:03d}.hdf5"
        got, want = group_data(out / name), group_data(split / name)
        assert sorted(got) == sorted(want), context
        for key in want:
            assert np.array_equal(got[key], want[key]), f"{context}: {name}: {key}"
    assert (out / "conservation.txt").read_bytes() == (split / "conservation.txt").read_bytes()
