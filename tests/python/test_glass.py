"""ics/make_glass.py: a small glass settled end-to-end by the real psph binary, and its cache."""

import hashlib
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from scipy.spatial import cKDTree

from conftest import ROOT, psph_binary
from ics.lattice import support_radius
from ics.make_glass import GlassSpec, default_cache_dir, glass, load_glass
from psph_tools.kernels import kernel_function
from psph_tools.snapshot import load_snapshot

N = 2000
SPEC = GlassSpec(N, seed=1, target=0.01, max_cycles=20)  # ~10 cycles of ~0.2 CPU s each


@pytest.fixture(scope="module")
def glass_file(tmp_path_factory):
    """The N = 2000 glass, settled by psph into a fresh cache directory."""
    return glass(SPEC, cache=tmp_path_factory.mktemp("glass_cache"), psph=psph_binary())


def fixed_h_scatter(pos, num_ngb=32.0):
    """std/mean of the cubic-spline density with one support radius H for all particles,
    (4 pi / 3) H^3 n = num_ngb, self term included, periodic unit box (brute force by pairs)."""
    n = pos.shape[0]
    support = support_radius(n, num_ngb)
    w = kernel_function("cubic-spline")
    tree = cKDTree(pos, boxsize=1.0)
    pairs = tree.sparse_distance_matrix(tree, support, output_type="coo_matrix")
    rho = np.full(n, w(0.0))
    np.add.at(rho, pairs.row, w(pairs.data / support))
    return rho.std() / rho.mean()


def nearest_distance(pos):
    """Distance of every point to its nearest periodic neighbour in the unit box."""
    d, _ = cKDTree(pos, boxsize=1.0).query(pos, k=2)
    return d[:, 1]


def test_glass_density_scatter_is_far_below_poisson(glass_file):
    # Independent of psph's own density: the fixed-H kernel density of a Poisson set of the same N
    # scatters by ~1/sqrt(effective neighbours) (measured 0.22 for N = 2000, 32 neighbours); a
    # settled glass has no kernel-scale density fluctuations left (measured 0.0067). Threshold
    # 0.1 x Poisson: 3x above the measured glass, 10x below a random set.
    pos, info = load_glass(glass_file)
    poisson = fixed_h_scatter(np.random.default_rng(12345).random((N, 3)))
    assert fixed_h_scatter(pos) < 0.1 * poisson
    # psph's own (adaptive-h) scatter per cycle: the random start (measured 0.56) falls to the
    # target 0.01 (or stops falling by 2% per cycle before max_cycles, then still below 0.02).
    scatter = info["DensityScatterPerCycle"]
    assert info["Cycles"] == len(scatter) - 1 <= SPEC.max_cycles
    assert scatter[0] > 0.3 and scatter[-1] < 0.02 and scatter[-1] < 0.05 * scatter[0]


def test_glass_particles_keep_apart_and_stay_in_the_box(glass_file):
    # Pressure forces push close pairs apart: the closest pair of the glass is > 0.5 of the mean
    # spacing N^(-1/3) (measured 0.67), while a random set of the same N has pairs at ~0.06 of it
    # (the expected closest of N^2/2 random pairs), checked too so the bound discriminates.
    pos, _ = load_glass(glass_file)
    spacing = N ** (-1.0 / 3.0)
    assert pos.shape == (N, 3) and np.all(pos >= 0.0) and np.all(pos < 1.0)
    assert nearest_distance(pos).min() > 0.5 * spacing
    assert nearest_distance(np.random.default_rng(12345).random((N, 3))).min() < 0.5 * spacing


def test_glass_file_is_a_psph_ic_with_the_recorded_scatter(glass_file, run_psph, tmp_path):
    # psph reads the cached glass as an IC (the /GlassSettle group is ignored) and its density at
    # TimeBegin has the scatter recorded by the settle: same positions, same h constraint, solved
    # to MaxNumNgbDeviation 1e-6 -> densities agree to ~1e-6, the scatter to 1e-3 relative.
    out = run_psph(tmp_path, glass_file, TimeMax=1e-4, BoxSize=1.0, KernelType=SPEC.kernel,
                   DesNumNgb=SPEC.num_ngb, SphFormulation="density-entropy")
    snap = load_snapshot(out / "snapshot_000.hdf5")
    _, info = load_glass(glass_file)
    recorded = info["DensityScatterPerCycle"][-1]
    assert snap.density.std() / snap.density.mean() == pytest.approx(recorded, rel=1e-3)


def test_cache_returns_the_same_file_without_running_psph(glass_file, tmp_path):
    # A psph path that does not exist would fail any run: the cached file must come back as it is.
    before = (glass_file.stat().st_mtime_ns, hashlib.sha256(glass_file.read_bytes()).hexdigest())
    again = glass(SPEC, cache=glass_file.parent, psph=tmp_path / "no-such-psph")
    assert again == glass_file
    assert (again.stat().st_mtime_ns, hashlib.sha256(again.read_bytes()).hexdigest()) == before


def test_failed_settle_leaves_no_cache_entry(tmp_path):
    cache = tmp_path / "cache"
    with pytest.raises(RuntimeError, match="psph exited"):
        glass(GlassSpec(64), cache=cache, psph="/bin/false")
    assert not cache.exists() or not any(cache.iterdir())


def test_killed_settle_leaves_no_cache_entry(tmp_path):
    # SIGKILL while psph runs (a stand-in that waits): no file appears under the glass's name,
    # and the next call would settle anew instead of returning a partial file.
    marker, fake = tmp_path / "started", tmp_path / "slow-psph"
    fake.write_text(f"#!/bin/sh\ntouch {marker}\nexec sleep 60\n")
    fake.chmod(0o755)
    cache = tmp_path / "cache"
    proc = subprocess.Popen([sys.executable, str(ROOT / "ics" / "make_glass.py"), "--n", "64",
                             "--cache", str(cache), "--psph", str(fake)], start_new_session=True)
    try:
        deadline = time.monotonic() + 30.0
        while not marker.exists() and time.monotonic() < deadline:
            time.sleep(0.05)
        assert marker.exists(), "the settle never started psph"
    finally:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
    assert not (cache / GlassSpec(64).key).exists()


def test_cache_directory_follows_the_environment(monkeypatch, tmp_path):
    monkeypatch.setenv("PSPH_GLASS_CACHE", str(tmp_path / "explicit"))
    assert default_cache_dir() == tmp_path / "explicit"
    monkeypatch.delenv("PSPH_GLASS_CACHE")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert default_cache_dir() == tmp_path / "xdg" / "psph" / "glass"
    monkeypatch.delenv("XDG_CACHE_HOME")
    assert default_cache_dir() == Path.home() / ".cache" / "psph" / "glass"
