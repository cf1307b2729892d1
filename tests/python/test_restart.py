"""Restart sets (docs/reliability.md, "Restart sets"): a Sedov ci run interrupted at a random step
and continued with `psph -r` on the same rank count (1 or 2) writes snapshots and a conservation
log bit for bit equal to those of an uninterrupted run; continued on another rank count it agrees
with it to roundoff; a set psph cannot continue is refused with one line and exit status 2,
writing nothing.

The same bitwise continuation holds with self-gravity (a 2000-particle Evrard sphere: the potential
and the relative opening criterion's old accelerations are particle fields of the set), and for
collisionless particles on two ranks (a 2000-particle Hernquist halo: each rank saves and reads
back the collisionless particles of its own segment with their steps).

One thread per rank: psph is then deterministic, so any difference is a restart bug. The runs
(params/sedov.param) stop at TimeMax 0.0102271 (10 Myr; 58 steps when written) with
TimeBetSnapshot 0.005, so restarts land inside output intervals and, in
test_one_rank_set_continues_on_two_ranks, at the end of one. Kill and signal steps come from an
RNG whose seed the failure messages print.
"""
import os
import random
import shutil
import signal
import subprocess
import time
from pathlib import Path

import h5py
import numpy as np
import pytest

from conftest import psph_binary
from psph_tools import evrard
from psph_tools.mpirun import mpirun_command
from psph_tools.rank_comparison import compare_runs
from psph_tools.param_file import physics_parameters
from psph_tools.suite.evrard import evrard_ic_writer, evrard_params
from psph_tools.suite.hernquist import hernquist_ic_writer, hernquist_params

ROOT = Path(__file__).resolve().parents[2]
PARAMS = physics_parameters(ROOT / "params" / "sedov.param") | {
    "TimeMax": "0.0102271", "TimeBetSnapshot": "0.005"}
SET_EVERY = 5  # RestartEveryNSteps of the interrupted runs
TIMEOUT_S = 300
# Continued on another rank count, a run sums over neighbours in another tree and over ranks in
# another order: the same arithmetic up to summation order, a few ulp per sum, which the
# remaining steps amplify (tests/mpi/rank_agreement.py: ~1e-12 for whole runs; measured here:
# conserved totals within 4e-13, particle fields equal). A wrongly restored state (a stale
# ghost, a lost wake-up, a step in the wrong bin) changes a density by O(1 / N_ngb) or a
# trajectory at first order in dt: far above this.
ACROSS_RANKS_RTOL = 1e-10
# Self-gravity: the Evrard sphere's first 0.2 time units (two output intervals, ~100 steps).
EVRARD_PARAMS = evrard_params(0.02, "pressure-entropy", time_max=0.2)
# Collisionless particles: a Hernquist halo (M = a = G = 1, eps 0.05 a) to t = 1.5 (0.28 of the
# dynamical time at the half-mass radius, ~50 steps), snapshots every 0.5.
HALO_PARAMS = hernquist_params(0.05, TimeMax=1.5, TimeBetSnapshot=0.5)


@pytest.fixture(scope="module")
def sedov_ic(sedov_ci_ic):
    return sedov_ci_ic


@pytest.fixture(scope="module")
def reference(tmp_path_factory, sedov_ic, run_psph):
    """The uninterrupted run, with no restart set before the final one: its OutputDir."""
    return run_psph(tmp_path_factory.mktemp("reference"), sedov_ic, **PARAMS)


@pytest.fixture(scope="module")
def reference_2(tmp_path_factory, sedov_ic, run_psph):
    """The same on 2 ranks: what a 2-rank run continued on 2 ranks must equal bit for bit."""
    return run_psph(tmp_path_factory.mktemp("reference2"), sedov_ic, ranks=2, **PARAMS)


@pytest.fixture(scope="module")
def seed():
    # PSPH_TEST_SEED repeats a failure whose message printed its seed.
    value = int(os.environ.get("PSPH_TEST_SEED", random.SystemRandom().randrange(2**32)))
    print(f"test_restart seed {value}")
    return value


@pytest.fixture(scope="module")
def evrard_ic(tmp_path_factory):
    path = tmp_path_factory.mktemp("evrard_ic") / "evrard_ic.hdf5"
    evrard_ic_writer(2000)(path)
    return path


@pytest.fixture(scope="module")
def halo_ic(tmp_path_factory):
    path = tmp_path_factory.mktemp("halo_ic") / "halo_ic.hdf5"
    hernquist_ic_writer(2000, seed=16)(path)
    return path


@pytest.fixture(scope="module")
def halo_reference_2(tmp_path_factory, halo_ic, run_psph):
    """The pure N-body halo on 2 ranks (collisionless particles decomposed and exchanged)."""
    return run_psph(tmp_path_factory.mktemp("halo_reference2"), halo_ic, ranks=2, **HALO_PARAMS)


@pytest.fixture(scope="module")
def evrard_reference(tmp_path_factory, evrard_ic, run_psph):
    return run_psph(tmp_path_factory.mktemp("evrard_reference"), evrard_ic, **EVRARD_PARAMS)


@pytest.fixture(scope="module")
def evrard_reference_2(tmp_path_factory, evrard_ic, run_psph):
    """The self-gravity run on 2 ranks (the tree walk across ranks)."""
    return run_psph(tmp_path_factory.mktemp("evrard_reference2"), evrard_ic, ranks=2,
                    **EVRARD_PARAMS)


def write_params(workdir, ic, base=None, **overrides):
    """The parameter file run_psph would write (InitCondFile, OutputDir workdir/out, base:
    PARAMS unless given)."""
    lines = [f"InitCondFile {ic}", f"OutputDir {workdir / 'out'}"]
    lines += [f"{k} {v}" for k, v in ((PARAMS if base is None else base) | overrides).items()]
    path = workdir / "run.param"
    path.write_text("\n".join(lines) + "\n")
    return path


def psph_command(param_file, ranks=1, restart=False):
    cmd = [str(psph_binary()), str(param_file)] + (["-r"] if restart else [])
    return mpirun_command(ranks, cmd, direct_single_rank=True)


def environment():
    return dict(os.environ, OMP_NUM_THREADS="1")


def start(param_file, ranks=1):
    """psph (under mpirun if ranks > 1) in a session of its own: mpirun and its ranks."""
    return subprocess.Popen(psph_command(param_file, ranks), stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=environment(),
                            start_new_session=True)


def session_members(sid):
    """The processes of session sid (mpirun puts each rank in a process group of its own)."""
    pids = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[3]) == sid:  # after pid (comm): state, ppid, pgrp, session
            pids.append(int(stat.parent.name))
    return pids


def kill_all(proc):
    """SIGKILL psph and, under mpirun, every rank at once, as a node failure would."""
    for pid in session_members(proc.pid):
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass


def wait_for_step(proc, step):
    """Read psph's output until the line of `step` (printed once the step is done)."""
    for line in proc.stdout:
        if line.startswith("step") and int(line.split()[1]) == step:
            return
    raise AssertionError(f"psph ended (status {proc.wait()}) before step {step}:\n"
                         f"{proc.stderr.read()}")


def interrupt(proc, step, sig):
    """Send sig once `step` is done (SIGKILL: to every process of the run); returns (exit
    status, stderr)."""
    wait_for_step(proc, step)
    if sig == signal.SIGKILL:
        kill_all(proc)
    else:
        proc.send_signal(sig)
    _, err = proc.communicate(timeout=TIMEOUT_S)
    return proc.returncode, err


def restart(param_file, ranks=1):
    result = subprocess.run(psph_command(param_file, ranks, restart=True), capture_output=True,
                            text=True, env=environment(), timeout=TIMEOUT_S)
    assert result.returncode == 0, f"psph -r failed ({result.returncode}):\n{result.stderr}"
    return result


def steps_of(out):
    return int(np.loadtxt(out / "conservation.txt", ndmin=2)[-1, 11])


def set_attrs(out):
    """Header and Run attributes of restart.0 of the set psph continues from: OutputDir/restart,
    or OutputDir/restart.old if a SIGKILL came between the two renames that commit a set (the
    step's line is printed before its set is committed; restart_set.cpp)."""
    current = out / "restart"
    with h5py.File((current if current.is_dir() else out / "restart.old") / "restart.0", "r") as f:
        return dict(f["Header"].attrs) | dict(f["Run"].attrs)


def particle_data(path):
    """Header Time and every dataset of every PartType<k> group ("PartType<k>/<name>"), rows
    sorted by ParticleIDs."""
    data = {}
    with h5py.File(path, "r") as f:
        for group in (name for name in f if name.startswith("PartType")):
            order = np.argsort(f[group]["ParticleIDs"][...])
            data |= {f"{group}/{k}": v[...][order] for k, v in f[group].items()}
        return {"Time": f["Header"].attrs["Time"]} | data


def assert_same_run(out, reference, context):
    """Every snapshot and the conservation log of out equal the reference's, bit for bit."""
    names = sorted(p.name for p in reference.glob("snapshot_*.hdf5"))
    assert sorted(p.name for p in out.glob("snapshot_*.hdf5")) == names, context
    for name in names:
        got, want = particle_data(out / name), particle_data(reference / name)
        assert sorted(got) == sorted(want), f"{context}: {name}: datasets differ"
        for key in want:
            assert np.array_equal(got[key], want[key]), f"{context}: {name}: {key} differs"
    log, want = (out / "conservation.txt").read_bytes(), (reference / "conservation.txt").read_bytes()
    assert log == want, f"{context}: conservation.txt differs"
    assert not list(out.glob("*.tmp")) and not (out / "restart.new").exists(), context


def assert_close_run(out, reference, context):
    """Every snapshot of out at the reference's times, each particle field and conserved total
    within ACROSS_RANKS_RTOL of the reference's (psph_tools.rank_comparison)."""
    names = sorted(p.name for p in reference.glob("snapshot_*.hdf5"))
    assert sorted(p.name for p in out.glob("snapshot_*.hdf5")) == names, context
    assert snapshot_times(out) == snapshot_times(reference), context
    for name in names:
        fields, totals = compare_runs(reference, out, name)
        for key, difference in (fields | totals).items():
            assert difference <= ACROSS_RANKS_RTOL, f"{context}: {name}: {key} {difference:.3e}"
    assert not list(out.glob("*.tmp")) and not (out / "restart.new").exists(), context


def test_sigkill_at_a_random_step_then_restart_is_bitwise(tmp_path, sedov_ic, reference, seed):
    rng = random.Random(seed)
    kill_step = rng.randrange(SET_EVERY + 1, steps_of(reference))
    context = f"seed {seed}, SIGKILL after step {kill_step}"
    param_file = write_params(tmp_path, sedov_ic, RestartEveryNSteps=SET_EVERY)
    status, _ = interrupt(start(param_file), kill_step, signal.SIGKILL)
    assert status == -signal.SIGKILL, context
    saved = set_attrs(tmp_path / "out")["Step"]
    # The last periodic set: that of kill_step itself if its write had finished.
    assert kill_step - SET_EVERY <= saved <= kill_step and saved % SET_EVERY == 0, context
    restart(param_file)
    assert_same_run(tmp_path / "out", reference, context)


def test_sigkill_with_self_gravity_then_restart_is_bitwise(tmp_path, evrard_ic, evrard_reference,
                                                          seed):
    rng = random.Random(seed + 7)
    kill_step = rng.randrange(SET_EVERY + 1, steps_of(evrard_reference))
    context = f"seed {seed}, self-gravity, SIGKILL after step {kill_step}"
    param_file = write_params(tmp_path, evrard_ic, EVRARD_PARAMS, RestartEveryNSteps=SET_EVERY)
    status, _ = interrupt(start(param_file), kill_step, signal.SIGKILL)
    assert status == -signal.SIGKILL, context
    restart(param_file)
    assert_same_run(tmp_path / "out", evrard_reference, context)


def test_sigkill_of_two_ranks_then_restart_on_two_is_bitwise(tmp_path, sedov_ic, reference_2,
                                                             seed):
    # Every rank killed at once; each continues from its own file: particles, ghosts, halo.
    rng = random.Random(seed + 6)
    kill_step = rng.randrange(SET_EVERY + 1, steps_of(reference_2))
    context = f"seed {seed}, SIGKILL of 2 ranks after step {kill_step}"
    param_file = write_params(tmp_path, sedov_ic, RestartEveryNSteps=SET_EVERY)
    interrupt(start(param_file, ranks=2), kill_step, signal.SIGKILL)
    saved = set_attrs(tmp_path / "out")
    assert saved["NumRanks"] == 2, context
    assert kill_step - SET_EVERY <= saved["Step"] <= kill_step, context
    assert saved["Step"] % SET_EVERY == 0, context
    restart(param_file, ranks=2)
    assert_same_run(tmp_path / "out", reference_2, context)


def kill_two_ranks_and_continue(tmp_path, ic, params, reference, rng, what):
    """A 2-rank run of ic with params writing sets every SET_EVERY steps, killed after a random
    step of the reference's, continued on 2 ranks: the same run as reference, bit for bit."""
    kill_step = rng.randrange(SET_EVERY + 1, steps_of(reference))
    context = f"{what}, SIGKILL of 2 ranks after step {kill_step}"
    param_file = write_params(tmp_path, ic, params, RestartEveryNSteps=SET_EVERY)
    interrupt(start(param_file, ranks=2), kill_step, signal.SIGKILL)
    assert set_attrs(tmp_path / "out")["NumRanks"] == 2, context
    restart(param_file, ranks=2)
    assert_same_run(tmp_path / "out", reference, context)


def test_sigkill_of_two_ranks_with_self_gravity_then_restart_on_two_is_bitwise(
        tmp_path, evrard_ic, evrard_reference_2, seed):
    # The gravity tree and what the ranks import of each other's are rebuilt from the restored
    # particles (in their saved order) at every force computation: nothing of them is saved.
    kill_two_ranks_and_continue(tmp_path, evrard_ic, EVRARD_PARAMS, evrard_reference_2,
                                random.Random(seed + 8), f"seed {seed}, self-gravity")


def test_sigkill_of_two_ranks_with_collisionless_particles_then_restart_on_two_is_bitwise(
        tmp_path, halo_ic, halo_reference_2, seed):
    # Each rank's file holds the collisionless particles of its segment, in its order, with their
    # steps; the run continues with the same decompositions (their cost is the saved bins) and the
    # same trees, so every PartType1 dataset and the log are the uninterrupted run's bytes.
    kill_two_ranks_and_continue(tmp_path, halo_ic, HALO_PARAMS, halo_reference_2,
                                random.Random(seed + 9), f"seed {seed}, collisionless")
    with h5py.File(halo_reference_2 / "snapshot_003.hdf5") as f:
        assert list(f["Header"].attrs["NumPart_Total"]) == [0, 2000, 0, 0, 0, 0]


def test_sigusr1_on_two_ranks_then_restart_on_two_is_bitwise(tmp_path, sedov_ic, reference_2,
                                                             seed):
    rng = random.Random(seed + 7)
    signal_step = rng.randrange(2, steps_of(reference_2) - 1)
    context = f"seed {seed}, SIGUSR1 after step {signal_step} on 2 ranks, restart on 2"
    param_file = write_params(tmp_path, sedov_ic)
    status, err = interrupt(start(param_file, ranks=2), signal_step, signal.SIGUSR1)
    assert status == 4, f"{context}: status {status}\n{err}"
    assert set_attrs(tmp_path / "out")["Step"] >= signal_step, context
    restart(param_file, ranks=2)
    assert_same_run(tmp_path / "out", reference_2, context)


def test_sigterm_writes_a_fresh_set_and_exits_4(tmp_path, sedov_ic, reference, seed):
    rng = random.Random(seed + 1)
    every = 10
    signal_step = rng.choice([s for s in range(every + 1, steps_of(reference) - 1) if s % every])
    context = f"seed {seed}, SIGTERM after step {signal_step}"
    param_file = write_params(tmp_path, sedov_ic, RestartEveryNSteps=every)
    status, err = interrupt(start(param_file), signal_step, signal.SIGTERM)
    assert status == 4, f"{context}: status {status}\n{err}"
    lines = err.splitlines()
    assert len(lines) == 1 and lines[0].startswith("psph: stopped by SIGTERM"), f"{context}: {err}"
    # Fresher than the last periodic set (a multiple of `every` below signal_step).
    assert set_attrs(tmp_path / "out")["Step"] >= signal_step, context
    restart(param_file)
    assert_same_run(tmp_path / "out", reference, context)


def interval_ends(reference):
    """The steps after which the reference wrote a snapshot (every particle synchronised)."""
    log = np.loadtxt(reference / "conservation.txt", ndmin=2)
    times = set(snapshot_times(reference))
    return [int(row[11]) for row in log[1:] if row[0] in times]


def test_one_rank_set_continues_on_two_ranks(tmp_path, sedov_ic, reference, seed):
    # Sets every `end` steps, end the first interval end: the set continued is the state at the
    # end of an output interval, where the next interval starts from the tree of the last step.
    end, next_end = interval_ends(reference)[:2]
    rng = random.Random(seed + 2)
    kill_step = rng.randrange(end + 1, min(next_end, 2 * end))
    context = f"seed {seed}, SIGKILL after step {kill_step}, restart on 2 ranks"
    param_file = write_params(tmp_path, sedov_ic, RestartEveryNSteps=end)
    interrupt(start(param_file), kill_step, signal.SIGKILL)
    assert set_attrs(tmp_path / "out")["Step"] == end, context
    restart(param_file, ranks=2)
    assert_close_run(tmp_path / "out", reference, context)
    assert set_attrs(tmp_path / "out")["NumRanks"] == 2, context


def test_one_rank_set_of_collisionless_particles_continues_on_two_ranks(tmp_path, halo_ic,
                                                                       halo_reference_2, seed):
    # Every rank reads the one file whole, keeps a share of the collisionless particles and the
    # domain decomposes them anew. The forces then are the two-rank walk's, not the set's one-rank
    # one: the run is not the reference's to roundoff but to the tree's error. The energy at every
    # output time within (1 + sqrt(2)) 1e-3 |E_pot| of the 2-rank reference's (each potential
    # within 1e-3 of the direct sum on one rank, sqrt(2) 1e-3 on two: test_hernquist_run), every
    # particle written once.
    rng = random.Random(seed + 10)
    kill_step = rng.randrange(SET_EVERY + 1, steps_of(halo_reference_2) - 1)
    context = f"seed {seed}, collisionless, SIGKILL after step {kill_step}, restart on 2 ranks"
    param_file = write_params(tmp_path, halo_ic, HALO_PARAMS, RestartEveryNSteps=SET_EVERY)
    interrupt(start(param_file), kill_step, signal.SIGKILL)
    assert set_attrs(tmp_path / "out")["NumRanks"] == 1, context
    restart(param_file, ranks=2)
    out = tmp_path / "out"
    assert set_attrs(out)["NumRanks"] == 2, context
    assert snapshot_times(out) == snapshot_times(halo_reference_2), context
    times = snapshot_times(out)
    got, want = (evrard.synchronised_energies(o, times) for o in (out, halo_reference_2))
    bound = (1.0 + np.sqrt(2.0)) * 1e-3 * np.abs(want["E_pot"])
    assert np.all(np.abs(got["E_tot"] - want["E_tot"]) <= bound), (context, got["E_tot"])
    with h5py.File(out / "snapshot_003.hdf5") as f:
        assert np.array_equal(f["PartType1/ParticleIDs"][...], np.arange(1, 2001)), context


def test_sigusr1_through_mpirun_then_one_rank(tmp_path, sedov_ic, reference_2, seed):
    # mpirun forwards SIGUSR1 to every rank (Open MPI's ess_base_forward_signals).
    rng = random.Random(seed + 3)
    signal_step = rng.randrange(2, steps_of(reference_2) - 1)
    context = f"seed {seed}, SIGUSR1 after step {signal_step} on 2 ranks, restart on 1"
    param_file = write_params(tmp_path, sedov_ic)
    status, err = interrupt(start(param_file, ranks=2), signal_step, signal.SIGUSR1)
    assert status == 4, f"{context}: status {status}\n{err}"
    assert "psph: stopped by SIGUSR1" in err, context
    saved = set_attrs(tmp_path / "out")
    assert saved["NumRanks"] == 2 and saved["Step"] >= signal_step, context
    assert sorted(p.name for p in (tmp_path / "out" / "restart").iterdir()) == [
        "restart.0", "restart.1"], context
    restart(param_file, ranks=1)
    assert_close_run(tmp_path / "out", reference_2, context)


def tree_state(folder):
    """(path, size, mtime) of everything below folder: what "nothing written" compares."""
    return sorted((str(p), p.stat().st_size, p.stat().st_mtime_ns) for p in folder.rglob("*"))


def set_format_version(out):
    with h5py.File(out / "restart" / "restart.0", "r+") as f:
        f["Header"].attrs["FormatVersion"] = np.int32(99)


def set_two_ranks(out):
    with h5py.File(out / "restart" / "restart.0", "r+") as f:
        f["Header"].attrs["NumRanks"] = np.int32(2)


def truncate(out):
    path = out / "restart" / "restart.0"
    os.truncate(path, path.stat().st_size // 2)


def remove_set(out):
    shutil.rmtree(out / "restart")


# case: (edit of the set, parameter overrides, words the one-line message must contain)
REFUSED = {
    "format_version": (set_format_version, {}, ["restart.0", "FormatVersion", "format 99"]),
    "formulation": (None, {"SphFormulation": "pressure-energy"},
                    ["run.param:", "SphFormulation", "pressure-energy", "pressure-entropy"]),
    "kernel": (None, {"KernelType": "wendland-c2"}, ["run.param:", "KernelType", "wendland-c2"]),
    "truncated": (truncate, {}, ["restart.0", "truncated"]),
    "missing_file": (set_two_ranks, {}, ["restart.1", "missing"]),
    "no_set": (remove_set, {}, ["restart", "no restart set"]),
    "time_max_before_set": (None, {"TimeMax": "0.005"}, ["run.param:", "TimeMax"]),
}


@pytest.mark.parametrize("case", REFUSED)
def test_a_set_psph_cannot_continue_is_refused(tmp_path, sedov_ic, reference, case):
    edit, overrides, words = REFUSED[case]
    out = tmp_path / "out"
    shutil.copytree(reference, out)  # its set: the final state, at TimeMax
    if edit:
        edit(out)
    param_file = write_params(tmp_path, sedov_ic, **overrides)
    before = tree_state(tmp_path)
    result = subprocess.run(psph_command(param_file, restart=True), capture_output=True,
                            text=True, env=environment(), timeout=TIMEOUT_S)
    assert result.returncode == 2, f"{case}: status {result.returncode}\n{result.stderr}"
    lines = result.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("psph: error: "), result.stderr
    for word in words:
        assert word in lines[0], f"{case}: '{word}' not in: {lines[0]}"
    assert result.stdout == "" and tree_state(tmp_path) == before, f"{case}: something was written"


def kill_when(proc, path, deadline):
    """SIGKILL proc as soon as path exists; whether it did before proc ended."""
    while time.monotonic() < deadline and proc.poll() is None and not path.exists():
        time.sleep(0.0002)
    inside = path.exists()
    proc.kill()
    proc.communicate(timeout=TIMEOUT_S)
    return inside


def test_kill_during_a_write_keeps_the_previous_set(tmp_path, sedov_ic, reference, seed):
    """SIGKILL inside a restart-set write (restart.new/ exists) or a snapshot write (its
    .<pid>.tmp exists): the last complete set continues the run bit for bit. Sets every step, so
    that most of the run is spent writing them."""
    rng = random.Random(seed + 4)
    inside = {"restart set": 0, "snapshot": 0}
    for trial in range(2):
        workdir = tmp_path / f"trial{trial}"
        workdir.mkdir()
        param_file = write_params(workdir, sedov_ic, RestartEveryNSteps=1)
        out = workdir / "out"
        proc = start(param_file)
        if trial % 2 == 0:
            kind, target = "restart set", out / "restart.new"
            wait_for_step(proc, rng.randrange(2, steps_of(reference) - 1))
        else:
            # 1 rank runs directly: proc is psph, whose process ID names the temporary file.
            name = f"snapshot_00{rng.randrange(1, 4)}.hdf5.{proc.pid}.tmp"
            kind, target = "snapshot", out / name
        inside[kind] += kill_when(proc, target, time.monotonic() + TIMEOUT_S)
        context = f"seed {seed}, trial {trial}: SIGKILL once {target.name} existed"
        assert (out / "restart").is_dir() or (out / "restart.old").is_dir(), context
        restart(param_file)
        assert_same_run(out, reference, context)
    assert inside["restart set"] >= 1 and inside["snapshot"] >= 1, f"seed {seed}: {inside}"


def snapshot_times(out):
    times = []
    for path in sorted(out.glob("snapshot_*.hdf5")):
        with h5py.File(path, "r") as f:
            times.append(float(f["Header"].attrs["Time"]))
    return times


def test_changed_output_keys_apply_from_the_next_interval(tmp_path, sedov_ic, reference, seed):
    # Killed inside the first output interval [0, 0.005] and continued with TimeBetSnapshot 0.002
    # and TimeMax 0.011: the interval in progress still ends at 0.005 (snapshot 001, bitwise the
    # reference's), later snapshots fall on 0 + k 0.002, and the run ends at the new TimeMax.
    rng = random.Random(seed + 5)
    kill_step = rng.randrange(SET_EVERY + 1, 30)
    context = f"seed {seed}, SIGKILL after step {kill_step}"
    interrupt(start(write_params(tmp_path, sedov_ic, RestartEveryNSteps=SET_EVERY)), kill_step,
              signal.SIGKILL)
    restart(write_params(tmp_path, sedov_ic, TimeBetSnapshot=0.002, TimeMax=0.011))
    out = tmp_path / "out"
    # Times are sums of a few doubles: equal to 1e-15 relative.
    np.testing.assert_allclose(snapshot_times(out), [0, 0.005, 0.006, 0.008, 0.01, 0.011],
                               rtol=1e-13, err_msg=context)
    got, want = particle_data(out / "snapshot_001.hdf5"), particle_data(reference / "snapshot_001.hdf5")
    for key in want:
        assert np.array_equal(got[key], want[key]), f"{context}: snapshot_001: {key} differs"
