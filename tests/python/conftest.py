"""pytest setup: make psph_tools (scripts/) and the IC generators (ics/) importable."""

import sys
from pathlib import Path

import h5py
import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
for folder in (ROOT / "scripts", ROOT / "ics"):
    if str(folder) not in sys.path:
        sys.path.insert(0, str(folder))


def _write_snapshot(path, time, box, pos, vel, mass, u, units=None, **datasets):
    """A psph-style snapshot: an IC file plus Time, /Units and extra PartType0 datasets."""
    from gadget_hdf5 import write_ic

    write_ic(path, pos, vel, mass, u, box)
    with h5py.File(path, "a") as f:
        f["Header"].attrs["Time"] = np.float64(time)
        if units is not None:
            g = f.create_group("Units")
            for name, value in zip(("UnitLength_in_cm", "UnitMass_in_g", "UnitVelocity_in_cm_per_s"), units):
                g.attrs[name] = np.float64(value)
            g.attrs["UnitTime_in_s"] = np.float64(units[0] / units[2])
        for name, values in datasets.items():
            f["PartType0"].create_dataset(name, data=np.asarray(values, dtype=np.float64))
    return path


@pytest.fixture
def write_snapshot():
    """Factory fixture: write_snapshot(path, time, box, pos, vel, mass, u, units=None, **datasets)."""
    return _write_snapshot
