"""psph_tools.snapshot.load_snapshot on IC files and psph-style snapshots."""

import h5py
import numpy as np

from ics.gadget_hdf5 import write_ic
from psph_tools.snapshot import choose_gamma, load_snapshot
from psph_tools.units import GADGET_UNITS


def test_ic_round_trip_uses_gadget_units(tmp_path):
    rng = np.random.default_rng(1)
    pos, vel = rng.uniform(0.0, 3.0, (20, 3)), rng.normal(size=(20, 3))
    mass, u = rng.uniform(1.0, 2.0, 20), rng.uniform(0.0, 1.0, 20)
    write_ic(tmp_path / "ic.hdf5", pos, vel, mass, u, 3.0)
    snap = load_snapshot(tmp_path / "ic.hdf5")
    assert snap.n == 20 and snap.time == 0.0 and snap.units == GADGET_UNITS
    np.testing.assert_array_equal(snap.box, [3.0, 3.0, 3.0])
    np.testing.assert_array_equal(snap.ids, np.arange(1, 21))
    for got, want in ((snap.pos, pos), (snap.vel, vel), (snap.mass, mass), (snap.u, u)):
        np.testing.assert_array_equal(got, want)
    assert snap.density is None and snap.h is None and snap.parameters == {} and snap.gamma is None
    assert choose_gamma(None, snap) == 5.0 / 3.0 and choose_gamma(1.4, snap) == 1.4


def test_snapshot_with_units_fields_and_parameters(tmp_path, write_snapshot):
    pos = np.array([[0.1, 0.2, 0.3], [1.0, 0.4, 0.2]])
    path = write_snapshot(tmp_path / "snap.hdf5", 0.25, (2.0, 0.5, 0.5), pos, np.zeros((2, 3)),
                          [1.0, 1.0], [1.5, 1.2], units=(3.0e18, 2.0e33, 1.0e5),
                          Density=[1.0, 0.125], Pressure=[1.0, 0.1], Entropy=[1.0, 2.0],
                          SmoothingLength=[0.1, 0.2])
    with h5py.File(path, "a") as f:
        f.create_group("Parameters").attrs["HydroFormulation"] = np.bytes_("pressure-entropy")
        f["Units"].attrs["UnitLength_in_cm"] = np.array([3.0e18])  # one-element array form
        f.create_group("HydroScheme").attrs["Adiabatic index"] = np.float64(1.4)
    snap = load_snapshot(path)
    assert snap.time == 0.25
    assert snap.units.length_cm == 3.0e18 and snap.units.mass_g == 2.0e33
    assert snap.units.time_s == 3.0e13
    np.testing.assert_array_equal(snap.box, [2.0, 0.5, 0.5])
    np.testing.assert_array_equal(snap.density, [1.0, 0.125])
    np.testing.assert_array_equal(snap.pressure, [1.0, 0.1])
    np.testing.assert_array_equal(snap.entropy, [1.0, 2.0])
    np.testing.assert_array_equal(snap.h, [0.1, 0.2])
    assert snap.parameters == {"HydroFormulation": "pressure-entropy"}
    assert snap.gamma == 1.4 and choose_gamma(None, snap) == 1.4 and choose_gamma(5.0 / 3.0, snap) == 5.0 / 3.0


def test_swift_names_and_units_read_as_psph_names(tmp_path):
    """A snapshot in SWIFT's naming (plural fields, /Units as U_L, U_M, U_t) loads with the same
    arrays and units as psph's names; its SmoothingLengths (h, not psph's support radius) is
    left out."""
    rng = np.random.default_rng(2)
    n = 5
    fields = {"Coordinates": rng.uniform(size=(n, 3)), "Velocities": rng.normal(size=(n, 3)),
              "Masses": rng.uniform(1.0, 2.0, n), "ParticleIDs": np.arange(1, n + 1),
              "InternalEnergies": rng.uniform(size=n), "Densities": rng.uniform(size=n),
              "Pressures": rng.uniform(size=n), "Entropies": rng.uniform(size=n),
              "SmoothingLengths": rng.uniform(size=n)}
    path = tmp_path / "swift.hdf5"
    with h5py.File(path, "w") as f:
        f.create_group("Header").attrs.update({"Time": 0.5, "BoxSize": [1.0, 2.0, 3.0]})
        f.create_group("Units").attrs.update({"Unit length in cgs (U_L)": 3.0e21,
                                              "Unit mass in cgs (U_M)": 2.0e43,
                                              "Unit time in cgs (U_t)": 3.0e16})
        gas = f.create_group("PartType0")
        for name, values in fields.items():
            gas[name] = values
    snap = load_snapshot(path)
    assert snap.time == 0.5 and snap.h is None and snap.potential is None
    assert (snap.units.length_cm, snap.units.mass_g) == (3.0e21, 2.0e43)
    assert abs(snap.units.time_s / 3.0e16 - 1.0) < 4.0 * np.finfo(float).eps  # two roundings
    for got, name in ((snap.pos, "Coordinates"), (snap.vel, "Velocities"), (snap.u, "InternalEnergies"),
                      (snap.density, "Densities"), (snap.pressure, "Pressures"),
                      (snap.entropy, "Entropies")):
        np.testing.assert_array_equal(got, fields[name])
