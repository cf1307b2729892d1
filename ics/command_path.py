"""The import path of an ics/ generator run as a command (`python ics/make_sod.py ...`).

Python then puts the script's folder, ics/, first on sys.path, where the package's modules would
be importable a second time under their bare names (lattice, not ics.lattice). Imported first by
a generator run as a command (its __package__ is empty), this module replaces ics/ on the path
by the repository root (for the package ics) and scripts/ (for psph_tools):

    if not __package__:  # run as a command: ics/command_path.py
        import command_path  # noqa: F401
"""

import sys
from pathlib import Path

ICS = Path(__file__).resolve().parent
ROOT = ICS.parent

sys.path[:] = [entry for entry in sys.path if Path(entry or ".").resolve() != ICS]
for folder in (ROOT / "scripts", ROOT):
    if str(folder) not in sys.path:
        sys.path.insert(0, str(folder))
