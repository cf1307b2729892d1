"""Load a psph (GADGET-HDF5) snapshot or IC file into numpy arrays.

Reads /Header (Time, BoxSize), /PartType0 (Coordinates, Velocities, ParticleIDs, Masses,
InternalEnergy and, when present, Density, Pressure, Entropy, SmoothingLength, Potential), /Units
(UnitLength_in_cm, UnitMass_in_g, UnitVelocity_in_cm_per_s; GADGET's defaults when absent, as in
IC files), the /Parameters attributes and the adiabatic index from /HydroScheme (None when
absent).

It reads SWIFT's snapshots of the same particles too, for comparisons on one IC: their plural
field names (InternalEnergies, Densities, Pressures, Entropies, Potentials) and their /Units
attributes ("Unit length in cgs (U_L)", ...). SWIFT's SmoothingLengths is the kernel's h, not
the support radius that psph writes, so it is not read (h stays None).
"""

from dataclasses import dataclass, field

import h5py
import numpy as np

from psph_tools.units import GADGET_UNITS, UnitSystem

OPTIONAL_FIELDS = {"density": "Density", "pressure": "Pressure", "entropy": "Entropy",
                   "h": "SmoothingLength", "potential": "Potential"}
SWIFT_NAMES = {"InternalEnergy": "InternalEnergies", "Density": "Densities",
               "Pressure": "Pressures", "Entropy": "Entropies", "Potential": "Potentials"}
SWIFT_UNITS = ("Unit length in cgs (U_L)", "Unit mass in cgs (U_M)", "Unit time in cgs (U_t)")


@dataclass
class Snapshot:
    """Gas particles of one snapshot in internal units (see units for the cgs factors)."""

    time: float
    box: np.ndarray  # side lengths (3,)
    units: UnitSystem
    ids: np.ndarray
    pos: np.ndarray  # (N, 3)
    vel: np.ndarray  # (N, 3)
    mass: np.ndarray
    u: np.ndarray  # specific internal energy
    density: np.ndarray | None = None
    pressure: np.ndarray | None = None
    entropy: np.ndarray | None = None
    h: np.ndarray | None = None  # kernel support radius
    potential: np.ndarray | None = None  # gravitational potential per unit mass (SelfGravity 1)
    gamma: float | None = None  # /HydroScheme "Adiabatic index"
    parameters: dict = field(default_factory=dict)

    @property
    def n(self):
        """Number of gas particles."""
        return self.ids.shape[0]


def _scalar(value):
    """A float from an HDF5 attribute stored as a scalar or a one-element array."""
    return float(np.asarray(value).reshape(-1)[0])


def _attr_text(value):
    """An HDF5 attribute as str (fixed-length strings come back as bytes)."""
    return value.decode() if isinstance(value, bytes) else value


def _units(f):
    """The /Units group as a UnitSystem, or GADGET's defaults when the file has none."""
    if "Units" not in f:
        return GADGET_UNITS
    a = f["Units"].attrs
    if "UnitLength_in_cm" not in a and all(name in a for name in SWIFT_UNITS):
        length, mass, time = (_scalar(a[name]) for name in SWIFT_UNITS)
        return UnitSystem(length, mass, length / time)
    return UnitSystem(_scalar(a["UnitLength_in_cm"]), _scalar(a["UnitMass_in_g"]),
                      _scalar(a["UnitVelocity_in_cm_per_s"]))


def _gamma(f):
    """The adiabatic index psph records in /HydroScheme, or None."""
    if "HydroScheme" not in f or "Adiabatic index" not in f["HydroScheme"].attrs:
        return None
    return _scalar(f["HydroScheme"].attrs["Adiabatic index"])


def _name(gas, name):
    """name, or SWIFT's name for that field when only it is in the group (None: neither)."""
    for candidate in (name, SWIFT_NAMES.get(name)):
        if candidate is not None and candidate in gas:
            return candidate
    return None


def load_snapshot(path):
    """Read path into a Snapshot (gas only)."""
    with h5py.File(path, "r") as f:
        header, gas = f["Header"].attrs, f["PartType0"]
        names = {key: _name(gas, name) for key, name in OPTIONAL_FIELDS.items()}
        optional = {key: gas[name][...] for key, name in names.items() if name is not None}
        params = {k: _attr_text(v) for k, v in f["Parameters"].attrs.items()} if "Parameters" in f else {}
        return Snapshot(time=_scalar(header["Time"]),
                        box=np.broadcast_to(np.asarray(header["BoxSize"], dtype=float), (3,)).copy(),
                        units=_units(f), ids=gas["ParticleIDs"][...], pos=gas["Coordinates"][...],
                        vel=gas["Velocities"][...], mass=gas["Masses"][...],
                        u=gas[_name(gas, "InternalEnergy") or "InternalEnergy"][...], gamma=_gamma(f), parameters=params, **optional)


def choose_gamma(requested, snap, default=5.0 / 3.0):
    """The adiabatic index to analyse with: requested if given, else the snapshot's, else default."""
    if requested is not None:
        return requested
    return snap.gamma if snap.gamma is not None else default
