"""scripts/suite: progress parsing, metrics/index writing, every problem's ICs and parameters
accepted by psph at size ci, the KH targets' configurations and options, resuming a killed run,
and `scripts/suite sod`, `kh-fig3` and `kh-fig4 --size ci` end to end."""

import io
import json
import os
import subprocess
import sys
from dataclasses import replace

import h5py
import numpy as np
import pytest

from conftest import ROOT, psph_binary
from psph_tools.suite import cli
from psph_tools.suite.progress import ProgressBar, format_seconds, parse_step
from psph_tools.suite.report import json_safe, write_index, write_metrics
from psph_tools.suite.runner import LEGS_WALL, mpirun_command, prepare, run, run_state, run_summary
from test_restart import kill_all, wait_for_step


def test_parse_step_reads_psph_step_lines():
    line = "step     12  t 1.234500e-02  dt 1.000e-03  active 2304  wall 0.020 s\n"
    assert parse_step(line) == (12, 0.012345)
    assert parse_step("psph 0.1.0: 2304 particles from ic.hdf5, 2 ranks\n") is None
    assert parse_step("run summary: steps 72, particle updates 165888\n") is None


def test_run_summary_adds_the_legs_of_a_resumed_run(tmp_path):
    # Each leg (here stopped by a signal after step 20, then continued to step 72) prints a
    # summary of its own steps; the run's cost is their sum, its steps the last step's number.
    log = tmp_path / "psph.log"
    assert run_summary(_write(log, "")) == (None, None, None)
    _write(log, "step     20  t 2e-02  dt 1e-03  active 100  wall 0.020 s\n"
                "run summary: steps 20, particle updates 2000, wall 1.5 s, updates per second 1.3e+03\n"
                "step     72  t 7e-02  dt 1e-03  active 100  wall 0.020 s\n"
                "run summary: steps 52, particle updates 5200, wall 4.0 s, updates per second 1.3e+03\n")
    assert run_summary(log) == (72, 7200, 5.5)


def _write(path, text):
    path.write_text(text)
    return path


class FakeClock:
    def __init__(self):
        self.now = 100.0

    def __call__(self):
        return self.now


def test_progress_bar_percent_elapsed_and_remaining():
    # 25% of TimeMax after 10 s: 30 s remain at the same rate.
    clock, out = FakeClock(), io.StringIO()
    bar = ProgressBar("sod/pressure-entropy", 0.1, 0.5, out, clock)
    clock.now += 10.0
    bar.update(7, 0.2)
    text = bar.text()
    assert " 25.0%" in text and "elapsed    10s" in text and "remaining ~30s" in text
    assert out.getvalue().count("\n") == 1  # not a terminal: one line per new 10%
    bar.update(8, 0.21)
    assert out.getvalue().count("\n") == 1
    bar.finish(True)
    assert "done in 10s (8 steps)" in out.getvalue()
    assert format_seconds(3725) == "1h02m" and format_seconds(185) == "3m05s"


def test_resumed_progress_bar_measures_its_rate_from_the_resumed_time():
    # Resumed at 50%, at 75% 10 s later: 10 s remain (not the 3.3 s of 75% in 10 s).
    clock, out = FakeClock(), io.StringIO()
    bar = ProgressBar("kh/pressure-entropy", 0.0, 1.0, out, clock, resumed=True)
    bar.update(500, 0.5)
    assert "remaining ~?" in bar.text()
    clock.now += 10.0
    bar.update(750, 0.75)
    assert " 75.0%" in bar.text() and "remaining ~10s" in bar.text()


def test_mpirun_flags():
    cmd = mpirun_command(2 * (os.cpu_count() or 1), ["psph", "run.param"])
    assert "--oversubscribe" in cmd and cmd[-2:] == ["psph", "run.param"]
    assert ("--allow-run-as-root" in cmd) == (os.geteuid() == 0)
    assert "--oversubscribe" not in mpirun_command(1, ["psph"])
    yield_at = cmd.index("mpi_yield_when_idle")
    assert cmd[yield_at - 1] == "--mca" and cmd[yield_at + 1] == "1"


def test_metrics_are_json_with_nan_as_null_and_index_lists_tests(tmp_path):
    for name in ("b-test", "a-test"):
        (tmp_path / name).mkdir()
        write_metrics(tmp_path / name, {"title": name.upper(), "size": "ci", "figures": ["x.png"],
                                        "status": {"run": {"ok": True, "wall_seconds": 1.5}},
                                        "runs": {"run": {"value": np.float64(0.25), "bad": float("nan"),
                                                         "series": [1.0, 2.0]}}})
    m = json.loads((tmp_path / "a-test" / "metrics.json").read_text())
    assert m["runs"]["run"] == {"value": 0.25, "bad": None, "series": [1.0, 2.0]}
    page = write_index(tmp_path).read_text()
    assert page.index("A-TEST") < page.index("B-TEST")
    assert "<img src='a-test/x.png'" in page and "0.25" in page
    assert json_safe({"k": (np.int64(3), float("inf"))}) == {"k": [3, None]}


@pytest.mark.parametrize("name", ["sod", "sedov", "kh", "kh-fig3", "kh-fig4", "kh-fig5", "kh-fig6", "blob",
                                  "turbulence", "evrard", "hernquist"])
def test_every_problem_makes_ics_and_parameters_psph_accepts(name, tmp_path):
    # TimeMax = TimeBegin: psph reads IC and parameters, computes the first forces and writes
    # snapshot 000, which is enough for the analysis of the problems that need no t > 0.
    problem = cli.PROBLEMS[name]()
    specs = problem.runs("ci", problem.default_formulations)
    # Two formulations at least; the N-body hernquist halo has no gas, hence one run.
    assert len({s.label for s in specs}) == len(specs) >= (1 if name == "hernquist" else 2)
    spec = specs[0]
    spec = replace(spec, params={**spec.params, "TimeMax": spec.params.get("TimeBegin", 0.0),
                                 "TimeBetSnapshot": 0})
    ranks = min(2, spec.max_ranks or 2)  # evrard: its suite runs on one rank
    result = run(spec, tmp_path / spec.label, psph_binary(), ranks, name, io.StringIO())
    assert result.ok, result.error
    assert [s.name for s in result.snapshots()] == ["snapshot_000.hdf5"]
    if name.startswith("kh") or name == "blob":
        metrics, figures = problem.analyse([result], tmp_path)
        assert all((tmp_path / f).stat().st_size > 5000 for f in figures)
        assert spec.label in metrics["runs"]


def test_kh_runs_the_papers_configuration_by_default_and_the_options_replace_parts_of_it():
    # Hopkins 2012, sections 3.1, 3.3, 4.3: quintic spline / 128, Morris & Monaghan viscosity with
    # the Balsara switch, the Wengen IC with its v_y seed of 4 km/s at lambda = 128 kpc.
    for size, particles in (("small", 125_000), ("paper", 1_000_000)):
        for spec in cli.PROBLEMS["kh"]().runs(size, ("pressure-entropy", "density-entropy")):
            p, setup = spec.params, spec.context["setup"]
            assert (p["KernelType"], p["DesNumNgb"], p["ArtViscScheme"], p["BalsaraSwitch"]) == \
                ("quintic-spline", 128, "morris-monaghan", 1)
            assert (setup.seed, setup.layout, setup.perturbation, setup.wavelength, setup.box) == \
                ("wengen", "lattice", 4.0, 128.0, (256.0, 256.0, 16.0))
            assert setup.particles == particles
    args = cli.parse_args(["kh", "--kernel", "wendland-c2-100", "--seed", "eigenmode", "--layout", "bcc"])
    spec = cli.make_problem("kh", args).runs("small", ("pressure-entropy",))[0]
    assert (spec.params["KernelType"], spec.params["DesNumNgb"]) == ("wendland-c2", 100)
    assert (spec.context["setup"].seed, spec.context["setup"].layout) == ("eigenmode", "bcc")
    fig3 = cli.PROBLEMS["kh-fig3"]().runs("small", ("pressure-entropy",))
    assert {s.label: s.params["ArtViscScheme"] for s in fig3} == {"morris-monaghan": "morris-monaghan",
                                                                  "constant": "constant"}
    fig4 = cli.PROBLEMS["kh-fig4"]().runs("small", ("pressure-entropy",))
    assert [(s.params["KernelType"], s.params["DesNumNgb"]) for s in fig4] == [
        ("core-triangle-quartic", 442), ("core-triangle-cubic", 128), ("quintic-spline", 128), ("cubic-spline", 32)]
    # One wavelength at the particle spacing of kh's small run (the 442-neighbour support needs the depth).
    assert fig4[0].context["setup"].particles / (128 * 128 * 24) == pytest.approx(125_000 / (256 * 256 * 16))


@pytest.mark.parametrize("argv, message", [
    (["kh-fig4", "--kernel", "cubic-32"], "kh-fig4 compares the kernels itself"),
    (["kh-fig3", "--seed", "eigenmode"], None),
    (["sod", "--seed", "eigenmode"], "--seed applies to the KH tests only, not to sod")])
def test_kh_options_are_refused_where_they_do_not_apply(argv, message, tmp_path):
    if message is None:  # accepted: kh-fig3 compares viscosities, the seed is free
        assert cli.make_problem(argv[0], cli.parse_args(argv)).overrides == {"seed": "eigenmode"}
        return
    proc = subprocess.run([str(ROOT / "scripts" / "suite"), *argv, "--out", str(tmp_path / "out")],
                          capture_output=True, text=True, env=dict(os.environ, PSPH_BINARY=str(psph_binary())))
    assert proc.returncode == 2 and proc.stderr.strip().count("\n") == 0 and message in proc.stderr
    assert not (tmp_path / "out").exists()


def datasets(path):
    """Every dataset of an HDF5 file by name (the header's attributes hold no state)."""
    out = {}
    with h5py.File(path) as f:
        f.visititems(lambda name, obj: out.update({name: obj[...]}) if isinstance(obj, h5py.Dataset) else None)
    return out


def test_resume_continues_a_killed_run_and_keeps_a_finished_one(tmp_path):
    # Sod ci on 1 rank with a restart set every 10 steps, SIGKILLed (psph and mpirun) after
    # step 25: the resumed run must end with the snapshots of an uninterrupted run bit for bit
    # (psph is deterministic on 1 rank, docs/reliability.md), and a finished run is not rerun.
    spec = cli.PROBLEMS["sod"]().runs("ci", ("pressure-entropy",))[0]
    spec = replace(spec, params={**spec.params, "RestartEveryNSteps": 10})
    reference = run(spec, tmp_path / "reference", psph_binary(), 1, "reference", io.StringIO())
    assert reference.ok, reference.error
    directory = tmp_path / "killed"
    param_file = prepare(spec, directory)
    proc = subprocess.Popen(mpirun_command(1, [str(psph_binary()), str(param_file)]), cwd=directory,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            env=dict(os.environ, OMP_NUM_THREADS="1"), start_new_session=True)
    wait_for_step(proc, 25)
    kill_all(proc)
    proc.communicate(timeout=60)
    assert run_state(directory) == "restartable"
    ic_written = (directory / "ic.hdf5").stat().st_mtime_ns
    (directory / LEGS_WALL).write_text("1000.0\n")  # as a first leg run by the suite leaves it
    resumed = run(spec, directory, psph_binary(), 1, "resumed", io.StringIO(), resume=True)
    assert resumed.ok, resumed.error
    assert 1000.0 < resumed.wall_seconds < 1000.0 + 600.0  # both legs
    assert (directory / "ic.hdf5").stat().st_mtime_ns == ic_written  # continued, not restarted
    assert [s.name for s in resumed.snapshots()] == [s.name for s in reference.snapshots()]
    for mine, theirs in zip(resumed.snapshots(), reference.snapshots()):
        a, b = datasets(mine), datasets(theirs)
        assert a.keys() == b.keys() and all(np.array_equal(a[k], b[k]) for k in a), mine.name
    assert run_state(directory) == "finished"
    log = (directory / "psph.log").read_text()
    again = run(spec, directory, psph_binary(), 1, "again", io.StringIO(), resume=True)
    assert again.ok and (directory / "psph.log").read_text() == log  # not rerun
    assert run_state(tmp_path / "nowhere") == "new"


@pytest.fixture(scope="module")
def sod_suite(tmp_path_factory):
    # --out relative to the working directory, as a user types it (psph runs inside each run
    # directory, so every path handed to it must be absolute: once it was not).
    out = tmp_path_factory.mktemp("suite")
    env = dict(os.environ, PSPH_BINARY=str(psph_binary()))
    proc = subprocess.run([str(ROOT / "scripts" / "suite"), "sod", "--size", "ci", "--out", out.name],
                          capture_output=True, text=True, env=env, timeout=600, cwd=out.parent)
    return out, proc


def test_suite_sod_ci_end_to_end(sod_suite):
    out, proc = sod_suite
    assert proc.returncode == 0, proc.stderr
    assert "100.0%" in proc.stderr and "done in" in proc.stderr
    m = json.loads((out / "sod" / "metrics.json").read_text())
    assert m["size"] == "ci" and set(m["runs"]) == {"pressure-entropy", "density-entropy", "pressure-energy"}
    for label, r in m["runs"].items():
        assert m["status"][label]["ok"]
        # At ci resolution (2304 particles, ~1.5 spacings per kernel radius in the light gas)
        # the measured L1 errors are 0.02-0.05; 0.1 is twice that. p* is set by the plateau
        # medians: within 10% of the exact 0.294.
        assert 0.0 < r["l1_rho"] < 0.1 and 0.0 < r["l1_vx"] < 0.1 and 0.0 < r["l1_p"] < 0.1
        assert r["p_star"] == pytest.approx(r["p_star_exact"], rel=0.1)
        assert r["time"] == pytest.approx(0.2)
        assert (out / "sod" / f"sod_{label}.png").stat().st_size > 10_000
    # The paper's point (Hopkins 2012, section 4.1): the pressure formulations remove most of
    # the pressure blip at the contact (measured 0.07 vs 0.17 of p* at ci).
    blip = {k: r["contact_blip_rel"] for k, r in m["runs"].items()}
    assert max(blip["pressure-entropy"], blip["pressure-energy"]) < blip["density-entropy"]
    page = (out / "index.html").read_text()
    assert all(f"sod/sod_{label}.png" in page for label in m["runs"])


@pytest.fixture(scope="module")
def ci_pages(sod_suite):
    """`scripts/suite sedov` and `kh` at size ci into the folder of the Sod suite run, one
    formulation each (CI time): the split of `scripts/suite all --size ci` that scripts/test runs
    (blob and the KH variants are left to scripts/suite)."""
    out, _ = sod_suite
    env = dict(os.environ, PSPH_BINARY=str(psph_binary()))
    procs = {}
    for name, formulations in (("sedov", ["density-entropy"]), ("kh", ["pressure-entropy"]),
                               ("turbulence", ["pressure-entropy", "density-entropy"])):
        procs[name] = subprocess.run([str(ROOT / "scripts" / "suite"), name, "--size", "ci",
                                      "--formulation", *formulations, "--out", str(out)],
                                     capture_output=True, text=True, env=env, timeout=900)
    return out, procs


@pytest.fixture(scope="module")
def kh_figure_pages(sod_suite):
    """`scripts/suite kh-fig3` and `kh-fig4` at size ci, 1 rank (at 5000 particles the halos of 2
    ranks cost more than they save), into the folder of the Sod suite run."""
    out, _ = sod_suite
    env = dict(os.environ, PSPH_BINARY=str(psph_binary()))
    return out, {name: subprocess.run([str(ROOT / "scripts" / "suite"), name, "--size", "ci", "--ranks", "1",
                                       "--out", str(out)], capture_output=True, text=True, env=env, timeout=900)
                 for name in ("kh-fig3", "kh-fig4")}


@pytest.mark.parametrize("name, labels", [
    ("kh-fig3", {"morris-monaghan", "constant"}),
    ("kh-fig4", {"core-triangle-quartic-442", "core-triangle-cubic-128", "quintic-128", "cubic-32"})])
def test_kh_fig3_and_fig4_at_ci_write_their_figures_and_metrics(kh_figure_pages, name, labels):
    out, procs = kh_figure_pages
    assert procs[name].returncode == 0, procs[name].stderr
    m = json.loads((out / name / "metrics.json").read_text())
    assert set(m["runs"]) == labels and all(s["ok"] for s in m["status"].values())
    page = (out / "index.html").read_text()
    assert all((out / name / f).stat().st_size > 5000 and f"{name}/{f}" in page for f in m["figures"])
    # Linear theory of the Wengen seed fitted over 0.5-1.5 tau_KH (psph_tools.kh.seeded_mode_amplitude).
    assert m["seed"] == "wengen" and m["seed_linear_rate_over_linear"] == pytest.approx(0.779, abs=1e-3)
    for label, r in m["runs"].items():
        assert r["end_time_tau"] == pytest.approx(0.7, abs=0.01)
        # The IC's mode is the seed (mode_amplitude returns dv_y on the lattice, to ~1%: the
        # SPH volumes at the interface), and at ci (5000 particles, support up to lambda / 4)
        # the mode is smeared but neither lost nor blown up: within a factor 3 of the seed.
        assert r["mode_amplitude"][0] == pytest.approx(1.0, abs=0.02), label
        assert all(1.0 / 3.0 < a < 3.0 for a in r["mode_amplitude"]), label
        assert np.isfinite(r["growth_rate_over_linear"]) and np.isfinite(r["final_mixed_fraction"])


def test_kh_mode_script_measures_snapshots_as_the_suite_does(kh_figure_pages, tmp_path):
    """scripts/kh_mode.py (the suite's measure for any code's snapshots of a suite IC) gives the
    suite's own mode amplitudes and growth rate for the kh-fig3 ci run: the same functions on
    the same files, so equal to roundoff."""
    out, procs = kh_figure_pages
    assert procs["kh-fig3"].returncode == 0, procs["kh-fig3"].stderr
    run = out / "kh-fig3" / "runs" / "morris-monaghan"
    result = tmp_path / "mode.json"
    subprocess.run([sys.executable, str(ROOT / "scripts" / "kh_mode.py"), "--target", "kh-fig3",
                    "--size", "ci", str(run / "ic.hdf5"), *map(str, sorted((run / "out").glob("snapshot_*.hdf5"))),
                    "--json", str(result)], check=True, capture_output=True, text=True, timeout=300)
    mine = json.loads(result.read_text())
    suite = json.loads((out / "kh-fig3" / "metrics.json").read_text())["runs"]["morris-monaghan"]
    for key in ("t_over_tau", "mode_amplitude", "mode_amplitude_dense", "mode_amplitude_light"):
        np.testing.assert_allclose(mine[key], suite[key], rtol=1e-12, atol=0, err_msg=key)
    assert mine["growth_rate_over_linear"] == pytest.approx(suite["growth_rate_over_linear"], rel=1e-12)


def test_suite_ci_sizes_of_sod_sedov_and_kh_share_one_index_page(ci_pages):
    out, procs = ci_pages
    for name, proc in procs.items():
        assert proc.returncode == 0, f"{name}: {proc.stderr}"
    page = (out / "index.html").read_text()
    for name in ("sod", "sedov", "kh", "turbulence"):
        m = json.loads((out / name / "metrics.json").read_text())
        assert m["runs"] and all(s["ok"] for s in m["status"].values()), name
        assert all(f"{name}/{figure}" in page for figure in m["figures"]), name
    sedov = json.loads((out / "sedov" / "metrics.json").read_text())["runs"]["density-entropy"]
    # Issue 4: adaptive steps with the limiter conserve energy to 1e-3 relative.
    assert sedov["abs_energy_error"] <= 1e-3
    kh = json.loads((out / "kh" / "metrics.json").read_text())["runs"]["pressure-entropy"]
    # The ci run (the paper's configuration, one wavelength, 5000 particles) reaches its
    # 0.7 tau_KH with the seeded mode still there: it must stay within a factor 3 of the seed
    # (a lost or blown-up mode leaves that range; growth is measured at size small).
    assert kh["end_time_tau"] == pytest.approx(0.7, abs=0.01)
    assert all(1.0 / 3.0 < a < 3.0 for a in kh["mode_amplitude"])
    turb = json.loads((out / "turbulence" / "metrics.json").read_text())["runs"]
    pe, de = turb["pressure-entropy"], turb["density-entropy"]
    # The driving stirs the ci box from rest to Mach ~0.2 by t = 1.5 (measured 0.19 with
    # TurbDriveAcceleration 0.25) and does work on it.
    assert 0.1 < pe["mach"][-1] < 0.4 and pe["injection_rate"] > 0.0
    # For isothermal gas pressure-entropy is density-entropy (x = c_s^2 m; docs/equations.md),
    # and with c_s = 1 even the arithmetic is the same: equal Mach numbers (measured bitwise).
    assert pe["mach"][-1] == pytest.approx(de["mach"][-1], rel=1e-12)
    # Energy bookkeeping at the synchronisation points: E_tot - E_in + E_out closes to the KDK
    # truncation error, measured 5.2e-5 of E_in at CourantFac 0.075 and 4x less at half the
    # steps (docs/turbulence.md); a bookkeeping error is far larger: one half kick of driving
    # work not counted is dt / (2 t_end) ~ 1e-3 of E_in, E_out (the viscous heating) is 5%.
    assert pe["energy_out"] > 0.01 * pe["energy_in"] > 0.0
    assert pe["energy_closure"] < 2e-4
