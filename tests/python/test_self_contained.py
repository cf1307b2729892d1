"""The repository stands alone: no tracked file names a file outside it (a sibling `shared`
folder of the development set-up) or an absolute path of a development machine. What a reader
needs from such files belongs in docs/ (e.g. docs/equations.md, docs/snapshot-readers.md)."""

import re
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]

# Built from pieces so that this file does not match itself.
OUTSIDE = re.compile("|".join([
    re.escape(".." + "/shared"),                      # the development set-up's shared folder
    "(?<![A-Za-z0-9_.~-])/" + "(?:work|root|home|Users|tmp)/",  # absolute development paths
]))


def tracked_files():
    result = subprocess.run(["git", "-C", str(ROOT), "ls-files", "-z"], capture_output=True)
    if result.returncode != 0:
        pytest.skip(f"not a git checkout ({result.stderr.decode().strip()}): no list of tracked files")
    return [ROOT / name for name in result.stdout.decode().split("\0") if name]


def test_tracked_files_name_no_path_outside_the_repository():
    files = tracked_files()
    assert len(files) > 100, "git ls-files listed too few files for this repository"
    hits = []
    for path in files:
        if not path.is_file():
            continue  # deleted in the work tree, not yet committed
        data = path.read_bytes()
        if b"\0" in data:
            continue  # binary (fuzz seeds)
        for number, line in enumerate(data.decode("utf-8", "replace").splitlines(), 1):
            if OUTSIDE.search(line):
                hits.append(f"{path.relative_to(ROOT)}:{number}: {line.strip()[:100]}")
    assert not hits, "paths outside the repository:\n" + "\n".join(hits)


@pytest.mark.parametrize("line", ["see " + ".." + "/shared/formats/x.md", "in /" + "work/main/out",
                                  "cd /" + "root/x", "/" + "home/u/psph", "scratch in /" + "tmp/kh48"])
def test_the_pattern_finds_each_kind_of_outside_path(line):
    assert OUTSIDE.search(line)


@pytest.mark.parametrize("line", ["docs/snapshot-readers.md", "OutputDir output/work/", "a/tmp/b",
                                  "tmp_path / 'ic.hdf5'"])
def test_the_pattern_leaves_paths_inside_the_repository(line):
    assert not OUTSIDE.search(line)
