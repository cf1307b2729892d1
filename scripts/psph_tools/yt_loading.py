"""Open a psph snapshot in yt with the units of the file, in either layout, in any unit system.

yt's swift frontend (SnapshotFormat swift) reads the file's /Units group itself. Its
gadget_hdf5 frontend (SnapshotFormat gadget, the default) does not: without a `unit_base` it
assumes kpc, 1e10 Msun and km/s whatever the file holds (yt 4.4.3). Given the /Units attributes as
`unit_base`, it takes length, mass and velocity from UnitLength_in_cm, UnitMass_in_g and
UnitVelocity_in_cm_per_s, time as length / velocity, and specific energy from UnitEnergy_in_cgs
/ UnitMass_in_g (docs/snapshot-readers.md). yt_unit_base builds that dictionary from a file;
load_in_yt is yt.load with it. tests/python/test_interop.py checks both layouts in non-default
units against the raw datasets.
"""

import h5py

GADGET_UNIT_NAMES = ("UnitLength_in_cm", "UnitMass_in_g", "UnitVelocity_in_cm_per_s",
                     "UnitTime_in_s", "UnitEnergy_in_cgs")


def is_swift_layout(f):
    """True for a file of the SWIFT layout (Header Code "SWIFT", which yt's swift frontend keys on)."""
    code = f["Header"].attrs.get("Code", b"")
    return (code.decode() if isinstance(code, bytes) else str(code)) == "SWIFT"


def yt_unit_base(path):
    """The unit_base yt.load needs for the psph snapshot at path: the GADGET layout's /Units
    attributes as floats, or None for the SWIFT layout (yt reads its units from the file)."""
    with h5py.File(path, "r") as f:
        if is_swift_layout(f):
            return None
        if "Units" not in f:
            raise ValueError(f"{path}: no /Units group (not a psph snapshot?)")
        units = f["Units"].attrs
        return {name: float(units[name]) for name in GADGET_UNIT_NAMES}


def load_in_yt(path, **kwargs):
    """yt.load(path) with the file's own units (yt_unit_base); kwargs go to yt.load. For a
    multi-file snapshot pass its .0 file."""
    import yt

    unit_base = yt_unit_base(path)
    if unit_base is not None:
        kwargs.setdefault("unit_base", unit_base)
    return yt.load(str(path), **kwargs)
