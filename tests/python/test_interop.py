"""psph snapshots load in yt, pynbody and swiftsimio with the values and units of the file.

The readers (scripts/requirements-interop.txt) are installed into the project venv on first use;
what each needs is in ../shared/formats/snapshot-readers.md. psph writes snapshot 000 of a small
BCC box in its default units (kpc, 1e10 Msun, km/s) in both layouts (SnapshotFormat gadget and
swift). Each reader's particle count, total mass in Msun, densities in g/cm^3 and positions in kpc
are compared with the raw datasets (h5py) times the file's own unit attributes.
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

ROOT = Path(__file__).resolve().parents[2]
REQUIREMENTS = ROOT / "scripts" / "requirements-interop.txt"
READERS = ("yt", "pynbody", "swiftsimio")

# The constants yt and astropy use (IAU 2015 B3 nominal solar mass; IAU 2015 B2 parsec).
MSUN_G = 1.98841586e33
KPC_CM = 3.0856775814913673e21

# Tolerances (snapshot-readers.md, section 1). pynbody's Msun differs from yt's by 2.1e-6: total
# masses in Msun have rtol 1e-5. yt's and unyt's kpc (3.085677581e21 cm) differ from the IAU value
# by 1.6e-10: positions in kpc have rtol 1e-9, densities in g/cm^3 (kpc^-3, 4.9e-10) rtol 2e-9.
# Roundoff (~1e-16 per operation) is far below all three. Particle counts and IDs are exact.
RTOL_MASS = 1e-5
RTOL_DENSITY = 2e-9
RTOL_KPC = 1e-9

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
    """A periodic cube of BCC particles (5% noise) with unequal masses and energies."""
    rng = np.random.default_rng(seed)
    pos = bcc_lattice(n_cells, np.zeros(3), np.full(3, box), perturbation=0.05, rng=rng)
    n = len(pos)
    mass, u = rng.uniform(1.0, 2.0, n) / n, rng.uniform(1.0, 1.5, n)
    write_ic(path, pos, np.zeros((n, 3)), mass, u, box)
    return n


def snapshot(tmp_path, run_psph, fmt):
    """Run psph to TimeMax 0 in default units and return (snapshot path, particle count)."""
    n = bcc_ic(tmp_path / "ic.hdf5")
    out = run_psph(tmp_path, tmp_path / "ic.hdf5", TimeMax=0, SnapshotFormat=fmt)
    return out / "snapshot_000.hdf5", n


def expected(path, fmt):
    """What every reader must report, from the raw datasets and the file's unit attributes."""
    with h5py.File(path) as f:
        gas, u = f["PartType0"], f["Units"].attrs
        if fmt == "swift":
            units = {"mass": u["Unit mass in cgs (U_M)"][0], "length": u["Unit length in cgs (U_L)"][0]}
            density = gas["Densities"]
        else:
            units = {"mass": u["UnitMass_in_g"], "length": u["UnitLength_in_cm"]}
            density = gas["Density"]
        order = np.argsort(gas["ParticleIDs"][...])
        return dict(n=len(order), ids=gas["ParticleIDs"][...][order],
                    mass_msun=gas["Masses"][...].sum() * units["mass"] / MSUN_G,
                    rho_cgs=density[...][order] * units["mass"] / units["length"] ** 3,
                    pos_kpc=gas["Coordinates"][...][order] * units["length"] / KPC_CM, units=units)


def by_id(ids, values):
    """values reordered by ascending particle ID."""
    return np.asarray(values)[np.argsort(np.asarray(ids))]


def check(reader, want, n, mass_msun, ids, rho_cgs, pos_kpc):
    """Compare one reader's view with the expected values (and print the worst errors)."""
    assert n == want["n"], reader
    np.testing.assert_array_equal(np.sort(np.asarray(ids)), want["ids"], err_msg=reader)
    pos_error = np.max(np.abs(by_id(ids, pos_kpc) - want["pos_kpc"]))
    errors = {"mass": abs(mass_msun / want["mass_msun"] - 1.0),
              "rho": np.max(np.abs(by_id(ids, rho_cgs) / want["rho_cgs"] - 1.0)),
              "pos": pos_error / np.max(want["pos_kpc"])}  # relative to the box's extent
    print(f"{reader}: relative errors " + ", ".join(f"{k} {v:.1e}" for k, v in errors.items()))
    assert errors["mass"] <= RTOL_MASS, (reader, errors)
    assert errors["rho"] <= RTOL_DENSITY, (reader, errors)
    assert errors["pos"] <= RTOL_KPC, (reader, errors)


def check_yt(yt, path, want, frontend):
    ds = yt.load(str(path))
    assert ds.dataset_type == frontend
    ad = ds.all_data()
    ids = ad["PartType0", "particle_index"].d
    check(f"yt {frontend}", want, len(ids), float(ad["PartType0", "particle_mass"].sum().to("Msun")),
          ids, ad["PartType0", "density"].to("g/cm**3").d,
          ad["PartType0", "particle_position"].to("kpc").d)
    assert all(ds.periodicity)


def check_pynbody(pynbody, path, want, snap_class):
    s = pynbody.load(str(path))
    assert type(s).__name__ == snap_class
    g = s.gas
    check(f"pynbody {snap_class}", want, len(g), float(g["mass"].sum().in_units("Msol")), g["iord"],
          g["rho"].in_units("g cm**-3"), g["pos"].in_units("kpc"))


def check_default_units(want):
    """The file's units are psph's defaults, 1e10 Msun and 1 kpc (up to the last bit of the text
    default of UnitLength_in_cm, which is 1 ulp below the IAU value)."""
    assert want["units"]["mass"] == pytest.approx(1e10 * MSUN_G, rel=1e-15)
    assert want["units"]["length"] == pytest.approx(KPC_CM, rel=1e-15)


def test_gadget_layout_loads_in_yt_and_pynbody(tmp_path, run_psph, readers):
    path, n = snapshot(tmp_path, run_psph, "gadget")
    want = expected(path, "gadget")
    assert want["n"] == n
    # yt's gadget frontend ignores /Units and assumes kpc and 1e10 Msun: the defaults must be those.
    check_default_units(want)
    check_yt(readers["yt"], path, want, "gadget_hdf5")
    check_pynbody(readers["pynbody"], path, want, "GadgetHDFSnap")


def test_swift_layout_loads_in_yt_pynbody_and_swiftsimio(tmp_path, run_psph, readers):
    path, n = snapshot(tmp_path, run_psph, "swift")
    want = expected(path, "swift")
    assert want["n"] == n
    check_default_units(want)
    check_yt(readers["yt"], path, want, "swift")
    check_pynbody(readers["pynbody"], path, want, "SwiftSnap")
    data = readers["swiftsimio"].load(str(path))
    assert data.metadata.gas_gamma[0] == 5.0 / 3.0  # /HydroScheme "Adiabatic index", float64
    gas = data.gas  # float64 before .to(): float32 arrays would overflow in g (snapshot-readers.md)
    mass_msun = float(gas.masses.astype(np.float64).sum().to("Msun"))
    check("swiftsimio", want, data.metadata.n_gas, mass_msun, gas.particle_ids,
          gas.densities.astype(np.float64).to("g/cm**3").value, gas.coordinates.to("kpc").value)
    np.testing.assert_array_equal(data.metadata.boxsize.to("kpc").value, [2.0, 2.0, 2.0])


def test_multi_file_gadget_snapshot_loads_from_its_0_file(tmp_path, run_psph, readers):
    """NumFilesPerSnapshot 3 (docs/snapshot-format.md): snapshot_000.0.hdf5 ... .2.hdf5 hold the
    particles in ParticleIDs order, split evenly; yt and pynbody load all of them from the .0 file
    (pynbody by the name without the file number), with the values of the files."""
    n = bcc_ic(tmp_path / "ic.hdf5")
    out = run_psph(tmp_path, tmp_path / "ic.hdf5", TimeMax=0, NumFilesPerSnapshot=3)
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
    want = {key: np.concatenate([p[key] for p in parts]) for key in ("ids", "rho_cgs", "pos_kpc")}
    want.update(n=n, mass_msun=sum(p["mass_msun"] for p in parts), units=parts[0]["units"])
    check_default_units(want)
    check_yt(readers["yt"], files[0], want, "gadget_hdf5")
    check_pynbody(readers["pynbody"], out / "snapshot_000", want, "GadgetHDFSnap")
