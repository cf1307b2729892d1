"""Kill during write: SIGKILL at any moment never leaves a half-written snapshot under its name.

psph writes each snapshot to <name>.<pid>.tmp, syncs it and only then renames it to <name>
(docs/snapshot-format.md). So wherever a run is killed, every snapshot_NNN.hdf5 in OutputDir is
complete: it opens, every PartType0 dataset has one row per particle, and its data equal bit for
bit those of the same snapshot of an uninterrupted run (one rank, one thread: psph is
deterministic). Only *.tmp files may be partial. Trials alternate between a kill at a random
moment of the run and one as soon as a randomly chosen snapshot's .tmp file appears (inside its
write); at least one kill must land inside a write, so the test cannot pass without that case.
"""
import os
import random
import signal
import subprocess
import time

import h5py
import numpy as np
from conftest import psph_binary
from test_psph_run import perturbed_bcc_ic

# 3456 particles, a snapshot every step: ~20 snapshots of ~0.4 MB in about a second of wall time.
PARAMS = dict(TimeMax=0.01, TimeBetSnapshot=0.0005, UnitLength_in_cm=1, UnitMass_in_g=1,
              UnitVelocity_in_cm_per_s=1)
TRIALS = 6
RUN_TIMEOUT_S = 120


def start_psph(workdir, ic):
    """Start psph in the background on the same parameter file that run_psph writes."""
    out = workdir / "out"
    lines = [f"InitCondFile {ic}", f"OutputDir {out}"] + [f"{k} {v}" for k, v in PARAMS.items()]
    (workdir / "run.param").write_text("\n".join(lines) + "\n")
    env = dict(os.environ, OMP_NUM_THREADS="1")
    proc = subprocess.Popen([str(psph_binary()), str(workdir / "run.param")], cwd=workdir, env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return proc, out


def wait_for(proc, path, deadline):
    """Poll until path exists or psph has ended."""
    while time.monotonic() < deadline and proc.poll() is None and not path.exists():
        time.sleep(0.0002)


def kill_once(workdir, ic, rng, wall_time, write_of=None):
    """One trial: start psph and SIGKILL it at a random moment of the run or, given write_of, as
    soon as snapshot number write_of is being written. Returns (output dir, .tmp file left?)."""
    proc, out = start_psph(workdir, ic)
    if write_of is None:
        time.sleep(rng.uniform(0.0, wall_time))
    else:
        temporary = out / f"snapshot_{write_of:03d}.hdf5.{proc.pid}.tmp"  # proc is psph itself
        wait_for(proc, temporary, time.monotonic() + RUN_TIMEOUT_S)
    proc.send_signal(signal.SIGKILL)
    proc.wait(timeout=RUN_TIMEOUT_S)
    tmp_left = out.is_dir() and any(p.suffix == ".tmp" for p in out.iterdir())
    return out, tmp_left


def particle_data(path):
    """Header Time and every PartType0 dataset of a snapshot, checked to be complete."""
    with h5py.File(path, "r") as f:
        n = int(f["Header"].attrs["NumPart_ThisFile"][0])
        data = {"Time": f["Header"].attrs["Time"]}
        for name, dset in f["PartType0"].items():
            assert dset.shape[0] == n, f"{path}: {name} has {dset.shape[0]} rows, not {n}"
            data[name] = dset[...]
    return data


def assert_same_as_reference(snapshot, reference):
    got, want = particle_data(snapshot), particle_data(reference)
    assert sorted(got) == sorted(want), f"{snapshot}: datasets {sorted(got)} != {sorted(want)}"
    for name in want:
        np.testing.assert_array_equal(got[name], want[name], err_msg=f"{snapshot}: {name}")


def test_sigkill_never_leaves_a_partial_snapshot(tmp_path, run_psph):
    ic = tmp_path / "ic.hdf5"
    n = perturbed_bcc_ic(ic, n_cells=12)
    (tmp_path / "reference").mkdir()
    start = time.monotonic()
    reference = run_psph(tmp_path / "reference", ic, **PARAMS)
    wall_time = time.monotonic() - start
    snapshots = sorted(p.name for p in reference.glob("snapshot_*.hdf5"))
    assert len(snapshots) > 10  # 21 at TimeBetSnapshot intervals: many writes to land in
    assert particle_data(reference / snapshots[0])["ParticleIDs"].size == n
    seed = random.SystemRandom().randrange(2**32)
    rng = random.Random(seed)
    kills_inside_a_write = 0
    for trial in range(TRIALS):
        workdir = tmp_path / f"trial{trial}"
        workdir.mkdir()
        write_of = rng.randrange(len(snapshots)) if trial % 2 else None
        out, tmp_left = kill_once(workdir, ic, rng, wall_time, write_of)
        written = sorted(out.glob("snapshot_*.hdf5")) if out.is_dir() else []
        for snapshot in written:
            assert snapshot.name in snapshots, f"seed {seed}: unexpected {snapshot.name}"
            assert_same_as_reference(snapshot, reference / snapshot.name)
        if write_of is not None and tmp_left:
            kills_inside_a_write += 1
            assert len(written) == write_of, f"seed {seed}: earlier snapshots missing"
    assert kills_inside_a_write >= 1, f"seed {seed}: no kill landed inside a snapshot write"
