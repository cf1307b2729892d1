"""Locations in the psph repository, and the import path of the IC generators (ics/) and the
plotting scripts (scripts/) that the problems reuse."""

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[3]
for folder in (ROOT / "ics", ROOT / "scripts"):
    if str(folder) not in sys.path:
        sys.path.insert(0, str(folder))
