"""Write gas initial conditions in the GADGET-HDF5 layout that psph reads.

Layout (one file, gas only in /PartType0): /Header attributes NumPart_ThisFile int32[6],
NumPart_Total and NumPart_Total_HighWord uint32[6], MassTable f8[6] (zeros: masses come from the
Masses dataset), Time, Redshift, BoxSize (f8 scalar for a cube, f8[3] otherwise),
NumFilesPerSnapshot int32, Flag_Entropy_ICs uint32[6] (0: InternalEnergy holds u),
Flag_DoublePrecision; datasets Coordinates, Velocities (N, 3 f8), ParticleIDs (uint64, 1..N),
Masses, InternalEnergy (or, with entropy=True, Entropy: the entropic function A of
P = A rho^gamma) and optionally SmoothingLength (kernel support radius), all f8.
"""

import os

import h5py
import numpy as np

N_TYPES = 6


def _box_attribute(box):
    """BoxSize: a float for a cube, three floats otherwise."""
    sides = np.broadcast_to(np.asarray(box, dtype=np.float64), (3,))
    if np.any(sides <= 0.0) or not np.all(np.isfinite(sides)):
        raise ValueError(f"box sides must be positive and finite, got {sides.tolist()}")
    return np.float64(sides[0]) if np.all(sides == sides[0]) else sides.copy()


def _count_array(n, dtype):
    """A per-type count array with n gas particles and no other types."""
    counts = np.zeros(N_TYPES, dtype=dtype)
    counts[0] = n
    return counts


def _write_header(group, n, box):
    """Fill /Header for n gas particles in box at time 0."""
    if n >= 2**31:
        raise ValueError(f"{n} particles do not fit NumPart_ThisFile (int32)")
    group.attrs["NumPart_ThisFile"] = _count_array(n, np.int32)
    group.attrs["NumPart_Total"] = _count_array(n & 0xFFFFFFFF, np.uint32)
    group.attrs["NumPart_Total_HighWord"] = _count_array(n >> 32, np.uint32)
    group.attrs["MassTable"] = np.zeros(N_TYPES, dtype=np.float64)
    group.attrs["Time"] = np.float64(0.0)
    group.attrs["Redshift"] = np.float64(0.0)
    group.attrs["BoxSize"] = _box_attribute(box)
    group.attrs["NumFilesPerSnapshot"] = np.int32(1)
    group.attrs["Flag_Entropy_ICs"] = np.zeros(N_TYPES, dtype=np.uint32)
    group.attrs["Flag_DoublePrecision"] = np.int32(1)


def _gas_fields(pos, vel, mass, u, h, thermal_name="InternalEnergy"):
    """Validated float64 arrays keyed by GADGET dataset name (u under thermal_name)."""
    pos = np.ascontiguousarray(pos, dtype=np.float64)
    n = pos.shape[0]
    if pos.shape != (n, 3):
        raise ValueError(f"positions must have shape (N, 3), got {pos.shape}")
    fields = {"Coordinates": pos, "Velocities": np.ascontiguousarray(vel, dtype=np.float64),
              "Masses": np.broadcast_to(np.asarray(mass, dtype=np.float64), (n,)),
              thermal_name: np.broadcast_to(np.asarray(u, dtype=np.float64), (n,))}
    if h is not None:
        fields["SmoothingLength"] = np.broadcast_to(np.asarray(h, dtype=np.float64), (n,))
    if fields["Velocities"].shape != (n, 3):
        raise ValueError(f"velocities must have shape ({n}, 3), got {fields['Velocities'].shape}")
    return fields


def _check_physical(fields, box):
    """Reject non-finite values, non-positive masses or h, negative u or A, positions outside box."""
    for name, values in fields.items():
        if not np.all(np.isfinite(values)):
            raise ValueError(f"{name} has non-finite values")
    for name in ("Masses", "SmoothingLength"):
        if name in fields and np.any(fields[name] <= 0.0):
            raise ValueError(f"{name} must be positive")
    for name in ("InternalEnergy", "Entropy"):
        if name in fields and np.any(fields[name] < 0.0):
            raise ValueError(f"{name} must be non-negative")
    sides = np.broadcast_to(np.asarray(box, dtype=np.float64), (3,))
    pos = fields["Coordinates"]
    if np.any(pos < 0.0) or np.any(pos >= sides):
        raise ValueError(f"Coordinates must lie in [0, BoxSize) = [0, {sides.tolist()})")


def write_ic(path, pos, vel, mass, u, box, h=None, entropy=False):
    """Write a GADGET-HDF5 gas IC file to path (via "<path>.tmp" and an atomic rename).

    pos, vel: (N, 3); mass, u, h: (N,) or scalars; box: side length or three side lengths.
    entropy=True: u holds the entropic function A, written as the Entropy dataset (psph then
    starts the entropy formulations from A itself; pressure-energy needs u).
    Particle IDs are 1..N in the order given. Returns the number of particles written.
    """
    fields = _gas_fields(pos, vel, mass, u, h, "Entropy" if entropy else "InternalEnergy")
    _check_physical(fields, box)
    n = fields["Coordinates"].shape[0]
    tmp = f"{path}.tmp"
    try:
        with h5py.File(tmp, "w") as f:
            _write_header(f.create_group("Header"), n, box)
            gas = f.create_group("PartType0")
            gas.create_dataset("ParticleIDs", data=np.arange(1, n + 1, dtype=np.uint64))
            for name, values in fields.items():
                gas.create_dataset(name, data=values)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)
    return n
