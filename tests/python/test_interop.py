"""psph snapshots load in yt, pynbody and swiftsimio with the values and units of the file.

The readers (scripts/requirements-interop.txt) are installed into the project venv on first use;
what each needs is in docs/snapshot-readers.md. psph writes snapshot 000 of a small BCC box in
both layouts (SnapshotFormat gadget and swift), in its default units (kpc, 1e10 Msun, km/s) and in
non-default ones (ODD_UNITS). Each reader's particle count, IDs, total mass in Msun, densities in
g/cm^3, positions in kpc, velocities in km/s, specific energies in (km/s)^2 and time in s are
compared with the raw datasets (h5py) times the file's own unit attributes. yt opens the files the
documented way, psph_tools.yt_loading.load_in_yt (docs/snapshot-format.md).
"""

import importlib
import importlib.util
import subprocess
import sys
from pathlib import Path

import h5py
import numpy as np
import pytest
from ics.gadget_hdf5 import write_ic
from ics.lattice import bcc_lattice
from psph_tools.yt_loading import load_in_yt

ROOT = Path(__file__).resolve().parents[2]
REQUIREMENTS = ROOT / "scripts" / "requirements-interop.txt"
READERS = ("yt", "pynbody", "swiftsimio")

# The constants yt and astropy use (IAU 2015 B3 nominal solar mass; IAU 2015 B2 parsec).
MSUN_G = 1.98841586e33
KPC_CM = 3.0856775814913673e21

# Tolerances (docs/snapshot-readers.md). pynbody's Msun differs from yt's by 2.1e-6: total masses
# in Msun have rtol 1e-5. yt's and unyt's kpc (3.085677581e21 cm) differ from the IAU value by
# 1.6e-10: positions in kpc have rtol 1e-9, densities in g/cm^3 (kpc^-3, 4.9e-10) rtol 2e-9.
# Velocities, specific energies and times involve cm, km and s only, exact unit ratios: their rtol
# 1e-12 is roundoff (~1e-16 per operation, a few operations) with a wide margin. Particle counts
# and IDs are exact.
RTOL_MASS = 1e-5
RTOL_DENSITY = 2e-9
RTOL_KPC = 1e-9
RTOL_EXACT_UNITS = 1e-12

# Non-default units: lengths in cm (the cgs case, where yt's gadget frontend on its own puts
# positions 3.1e21 times too far), a mass unit of 1.989e43 g (3e-4 from yt's 1e10 Msun) and
# velocities in 30 km/s. For swiftsimio, which rounds each unit to 5 significant figures of its
# nearest base unit (docs/snapshot-readers.md), the mass unit becomes 1.0003e10 Msun (6e-7 off) and
# the time unit 3.3333e-7 s (1e-5 off): its values are checked against those rounded units.
ODD_UNITS = {"UnitLength_in_cm": 1.0, "UnitMass_in_g": 1.989e43, "UnitVelocity_in_cm_per_s": 3.0e6}
SWIFTSIMIO_UNIT_RTOL = 5e-5  # "%.5g" rounding: half a unit of the 5th significant digit, at most
TIME = 0.25  # TimeBegin = TimeMax: snapshot 000 at a time that is not 0

# yt 4.4.3's swift frontend calls float()/int() on SWIFT's 1-element array attributes, which
# numpy 2.3 deprecates (and 2.4 refuses: hence numpy==2.3.5 in scripts/requirements.txt).
pytestmark = pytest.mark.filterwarnings(
    "ignore:Conversion of an array with ndim > 0:DeprecationWarning")

# pip's messages when the package index cannot be reached at all.
NO_NETWORK = ("NewConnectionError", "Failed to establish a new connection", "Connection refused",
              "Network is unreachable", "No route to host", "Temporary failure in name resolution",
              "Name or service not known", "ConnectTimeoutError", "ReadTimeoutError", "ProxyError")


def _missing_readers():
    return [name for name in READERS if importlib.util.find_spec(name) is None]


def _install_readers():
    """pip-install scripts/requirements-interop.txt into the project venv, which runs this test."""
    venv = ROOT / ".venv"
    if Path(sys.prefix).resolve() != venv.resolve():
        pytest.fail(f"yt/pynbody/swiftsimio are missing and pytest runs in {sys.prefix}, not in the "
                    f"project venv: run scripts/test or {venv}/bin/python -m pytest")
    cmd = [sys.executable, "-m", "pip", "install", "-q", "-r", str(REQUIREMENTS)]
    result = subprocess.run(cmd, capture_output=True, text=True, timeout=1800)
    if result.returncode == 0:
        importlib.invalidate_caches()
        return
    tail = "\n".join(result.stderr.strip().splitlines()[-5:])
    if any(marker in result.stderr for marker in NO_NETWORK):
        pytest.skip(f"cannot install yt/pynbody/swiftsimio (no network?): {' '.join(cmd)}:\n{tail}")
    pytest.fail(f"{' '.join(cmd)} failed:\n{tail}")


@pytest.fixture(scope="module")
def readers():
    """The modules yt, pynbody and swiftsimio, installed first if any is missing."""
    if _missing_readers():
        _install_readers()
        assert not _missing_readers(), f"still not importable after pip: {_missing_readers()}"
    modules = {name: importlib.import_module(name) for name in READERS}
    modules["yt"].set_log_level(40)  # errors only
    return modules


def bcc_ic(path, n_cells=5, box=2.0, seed=6):
    """A periodic cube of BCC particles (5% noise) with unequal masses, energies and velocities."""
    rng = np.random.default_rng(seed)
    pos = bcc_lattice(n_cells, np.zeros(3), np.full(3, box), perturbation=0.05, rng=rng)
    n = len(pos)
    mass, u = rng.uniform(1.0, 2.0, n) / n, rng.uniform(1.0, 1.5, n)
    write_ic(path, pos, rng.normal(0.0, 1.0, (n, 3)), mass, u, box)
    return n


def snapshot(tmp_path, run_psph, fmt, units=None):
    """Run psph to TimeMax = TimeBegin in the given units (default: psph's) and return
    (snapshot path, particle count)."""
    n = bcc_ic(tmp_path / "ic.hdf5")
    out = run_psph(tmp_path, tmp_path / "ic.hdf5", TimeBegin=TIME, TimeMax=TIME, SnapshotFormat=fmt,
                   **(units or {}))
    return out / "snapshot_000.hdf5", n


def file_units(path):
    """The file's units in cgs: mass, length, velocity (either layout)."""
    with h5py.File(path) as f:
        u = f["Units"].attrs
        if "Unit mass in cgs (U_M)" in u:
            length = u["Unit length in cgs (U_L)"][0]
            return {"mass": u["Unit mass in cgs (U_M)"][0], "length": length,
                    "velocity": length / u["Unit time in cgs (U_t)"][0]}
        return {"mass": u["UnitMass_in_g"], "length": u["UnitLength_in_cm"],
                "velocity": u["UnitVelocity_in_cm_per_s"]}


def expected(path, fmt, units=None):
    """What every reader must report, from the raw datasets and the file's unit attributes (or the
    given units in cgs: mass, length, velocity)."""
    units = units or file_units(path)
    gram, cm, cm_s = units["mass"], units["length"], units["velocity"]
    names = {"rho": "Densities", "u": "InternalEnergies"} if fmt == "swift" else \
        {"rho": "Density", "u": "InternalEnergy"}
    with h5py.File(path) as f:
        gas = f["PartType0"]
        order = np.argsort(gas["ParticleIDs"][...])
        return dict(n=len(order), ids=gas["ParticleIDs"][...][order],
                    mass_msun=gas["Masses"][...].sum() * gram / MSUN_G,
                    rho_cgs=gas[names["rho"]][...][order] * gram / cm**3,
                    pos_kpc=gas["Coordinates"][...][order] * cm / KPC_CM,
                    vel_kms=gas["Velocities"][...][order] * cm_s / 1e5,
                    u_kms2=gas[names["u"]][...][order] * (cm_s / 1e5) ** 2,
                    time_s=np.ravel(f["Header"].attrs["Time"])[0] * cm / cm_s, units=units)


def by_id(ids, values):
    """values reordered by ascending particle ID."""
    return np.asarray(values)[np.argsort(np.asarray(ids))]


def max_relative_error(got, want):
    """max |got - want| / max |want| (relative to the largest value: positions and velocities
    pass through zero)."""
    return float(np.max(np.abs(np.asarray(got) - want)) / np.max(np.abs(want)))


def check(reader, want, view):
    """Compare one reader's view (n, ids, mass_msun, and per-particle arrays in any order, with
    ids) with the expected values, and print the worst errors."""
    assert view["n"] == want["n"], reader
    np.testing.assert_array_equal(np.sort(np.asarray(view["ids"])), want["ids"], err_msg=reader)
    ordered = {key: by_id(view["ids"], view[key]) for key in ("rho_cgs", "pos_kpc", "vel_kms", "u_kms2")}
    errors = {"mass": abs(view["mass_msun"] / want["mass_msun"] - 1.0),
              "rho": np.max(np.abs(ordered["rho_cgs"] / want["rho_cgs"] - 1.0)),
              "pos": max_relative_error(ordered["pos_kpc"], want["pos_kpc"]),
              "vel": max_relative_error(ordered["vel_kms"], want["vel_kms"]),
              "u": np.max(np.abs(ordered["u_kms2"] / want["u_kms2"] - 1.0)),
              "time": abs(view["time_s"] / want["time_s"] - 1.0)}
    print(f"{reader}: relative errors " + ", ".join(f"{k} {v:.1e}" for k, v in errors.items()))
    tolerance = {"mass": RTOL_MASS, "rho": RTOL_DENSITY, "pos": RTOL_KPC, "vel": RTOL_EXACT_UNITS,
                 "u": RTOL_EXACT_UNITS, "time": RTOL_EXACT_UNITS}
    assert all(errors[k] <= tolerance[k] for k in errors), (reader, errors)


def check_yt(yt_ds, want, frontend):
    """A yt dataset (opened by load_in_yt) against want."""
    assert yt_ds.dataset_type == frontend
    gas = yt_ds.all_data()
    ids = gas["PartType0", "particle_index"].d
    check(f"yt {frontend}", want, dict(
        n=len(ids), ids=ids, mass_msun=float(gas["PartType0", "particle_mass"].sum().to("Msun")),
        rho_cgs=gas["PartType0", "density"].to("g/cm**3").d,
        pos_kpc=gas["PartType0", "particle_position"].to("kpc").d,
        vel_kms=gas["PartType0", "particle_velocity"].to("km/s").d,
        u_kms2=gas["PartType0", "specific_thermal_energy"].to("km**2/s**2").d,
        time_s=float(yt_ds.current_time.to("s"))))
    assert all(yt_ds.periodicity)


def check_pynbody(pynbody, path, want, snap_class):
    s = pynbody.load(str(path))
    assert type(s).__name__ == snap_class
    g = s.gas
    check(f"pynbody {snap_class}", want, dict(
        n=len(g), ids=g["iord"], mass_msun=float(g["mass"].in_units("Msol").sum()),
        rho_cgs=g["rho"].in_units("g cm**-3"), pos_kpc=g["pos"].in_units("kpc"),
        vel_kms=g["vel"].in_units("km s**-1"), u_kms2=g["u"].in_units("km**2 s**-2"),
        time_s=float(s.properties["time"].in_units("s"))))


def swiftsimio_units(data, path):
    """swiftsimio's units of the file in cgs (mass, length, velocity), each checked to be the
    file's to its 5 significant figures."""
    units = {"mass": float(data.units.mass.to("g")), "length": float(data.units.length.to("cm")),
             "velocity": float((data.units.length / data.units.time).to("cm/s"))}
    own = file_units(path)
    for key in ("mass", "length"):
        assert units[key] == pytest.approx(own[key], rel=SWIFTSIMIO_UNIT_RTOL), key
    assert units["velocity"] == pytest.approx(own["velocity"], rel=2 * SWIFTSIMIO_UNIT_RTOL)
    return units


def check_swiftsimio(swiftsimio, path):
    data = swiftsimio.load(str(path))
    assert data.metadata.gas_gamma[0] == 5.0 / 3.0  # /HydroScheme "Adiabatic index", float64
    want = expected(path, "swift", swiftsimio_units(data, path))
    gas = data.gas  # float64 before .to(): float32 arrays would overflow in g (snapshot-readers.md)
    check("swiftsimio", want, dict(
        n=data.metadata.n_gas, ids=gas.particle_ids,
        mass_msun=float(gas.masses.astype(np.float64).sum().to("Msun")),
        rho_cgs=gas.densities.astype(np.float64).to("g/cm**3").value,
        pos_kpc=gas.coordinates.to("kpc").value, vel_kms=gas.velocities.to("km/s").value,
        u_kms2=gas.internal_energies.to("km**2/s**2").value,
        time_s=float(data.metadata.time.to("s"))))
    box_kpc = data.metadata.boxsize.to("kpc").value
    np.testing.assert_allclose(box_kpc, 2.0 * want["units"]["length"] / KPC_CM, rtol=RTOL_KPC)


def check_default_units(want):
    """The file's units are psph's defaults, 1e10 Msun and 1 kpc (up to the last bit of the text
    default of UnitLength_in_cm, which is 1 ulp below the IAU value)."""
    assert want["units"]["mass"] == pytest.approx(1e10 * MSUN_G, rel=1e-15)
    assert want["units"]["length"] == pytest.approx(KPC_CM, rel=1e-15)


def check_odd_units(want):
    """The file's units are ODD_UNITS."""
    assert want["units"]["mass"] == ODD_UNITS["UnitMass_in_g"]
    assert want["units"]["length"] == ODD_UNITS["UnitLength_in_cm"]
    assert want["units"]["velocity"] == pytest.approx(ODD_UNITS["UnitVelocity_in_cm_per_s"], rel=1e-15)


@pytest.mark.parametrize("units", ["default", "odd"])
def test_gadget_layout_loads_in_yt_and_pynbody(tmp_path, run_psph, readers, units):
    path, n = snapshot(tmp_path, run_psph, "gadget", ODD_UNITS if units == "odd" else None)
    want = expected(path, "gadget")
    assert want["n"] == n
    (check_odd_units if units == "odd" else check_default_units)(want)
    check_yt(load_in_yt(path), want, "gadget_hdf5")
    check_pynbody(readers["pynbody"], path, want, "GadgetHDFSnap")
    if units == "odd":
        # Why load_in_yt: yt.load alone assumes kpc (here 3.1e21 cm units too far) in this file.
        plain = readers["yt"].load(str(path)).all_data()["PartType0", "particle_position"].to("kpc").d
        assert np.max(plain) == pytest.approx(np.max(want["pos_kpc"]) * KPC_CM, rel=RTOL_KPC)


@pytest.mark.parametrize("units", ["default", "odd"])
def test_swift_layout_loads_in_yt_pynbody_and_swiftsimio(tmp_path, run_psph, readers, units):
    path, n = snapshot(tmp_path, run_psph, "swift", ODD_UNITS if units == "odd" else None)
    want = expected(path, "swift")
    assert want["n"] == n
    (check_odd_units if units == "odd" else check_default_units)(want)
    check_yt(load_in_yt(path), want, "swift")
    check_pynbody(readers["pynbody"], path, want, "SwiftSnap")
    check_swiftsimio(readers["swiftsimio"], path)


def test_multi_file_gadget_snapshot_loads_from_its_0_file(tmp_path, run_psph, readers):
    """NumFilesPerSnapshot 3 (docs/snapshot-format.md): snapshot_000.0.hdf5 ... .2.hdf5 hold the
    particles in ParticleIDs order, split evenly; yt and pynbody load all of them from the .0 file
    (pynbody by the name without the file number), with the values of the files."""
    n = bcc_ic(tmp_path / "ic.hdf5")
    out = run_psph(tmp_path, tmp_path / "ic.hdf5", TimeBegin=TIME, TimeMax=TIME, NumFilesPerSnapshot=3,
                   **ODD_UNITS)
    files = [out / f"snapshot_000.{k}.hdf5" for k in range(3)]
    assert all(f.exists() for f in files), sorted(p.name for p in out.iterdir())
    assert not (out / "snapshot_000.hdf5").exists()
    raw_ids = []
    for k, f in enumerate(files):
        with h5py.File(f) as h:
            assert h["Header"].attrs["NumFilesPerSnapshot"] == 3
            assert h["Header"].attrs["NumPart_Total"][0] == n
            assert h["Header"].attrs["NumPart_ThisFile"][0] == n * (k + 1) // 3 - n * k // 3
            raw_ids.append(h["PartType0/ParticleIDs"][...])
    assert np.all(np.diff(np.concatenate(raw_ids).astype(np.int64)) > 0)  # files in order: ID order
    parts = [expected(f, "gadget") for f in files]  # each sorted by ID: concatenated, all sorted
    keys = ("ids", "rho_cgs", "pos_kpc", "vel_kms", "u_kms2")
    want = {key: np.concatenate([p[key] for p in parts]) for key in keys}
    want.update(n=n, mass_msun=sum(p["mass_msun"] for p in parts), units=parts[0]["units"],
                time_s=parts[0]["time_s"])
    check_odd_units(want)
    check_yt(load_in_yt(files[0]), want, "gadget_hdf5")
    check_pynbody(readers["pynbody"], out / "snapshot_000", want, "GadgetHDFSnap")
