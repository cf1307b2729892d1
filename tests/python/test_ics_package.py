"""ics/ is a package (ics.make_sod, ics.lattice, ...) below psph_tools.suite, and its generators
still run as commands (`python ics/make_sod.py ...`, as README.md and docs/ show)."""

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
MODULES = sorted(p.stem for p in (ROOT / "ics").glob("*.py") if p.stem != "__init__")
COMMANDS = sorted(p.name for p in (ROOT / "ics").glob("make_*.py"))


def test_importing_every_ics_module_loads_no_suite_module_and_no_bare_copy(tmp_path):
    # A fresh interpreter with the two entries scripts/suite puts on PYTHONPATH: importing all of
    # ics must not pull in psph_tools.suite (which imports ics: that was an import loop), nor
    # load an ics module a second time under its bare name (lattice beside ics.lattice).
    code = ("import sys\n"
            f"for name in {MODULES!r}:\n"
            "    __import__('ics.' + name)\n"
            "print(' '.join(sorted(sys.modules)))\n")
    env = {"PYTHONPATH": f"{ROOT}:{ROOT / 'scripts'}", "PATH": "/usr/bin:/bin"}
    result = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env,
                            capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    loaded = set(result.stdout.split())
    assert {f"ics.{name}" for name in MODULES} <= loaded
    assert not [m for m in loaded if m.startswith("psph_tools.suite")]
    assert not set(MODULES) & loaded


@pytest.mark.parametrize("command", COMMANDS)
def test_generator_runs_as_a_command_from_any_directory(tmp_path, command):
    # No PYTHONPATH: a user's `python ics/make_x.py` from elsewhere (ics/command_path.py).
    result = subprocess.run([sys.executable, str(ROOT / "ics" / command), "--help"], cwd=tmp_path,
                            env={"PATH": "/usr/bin:/bin"}, capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    assert result.stdout.startswith(f"usage: {command}")
