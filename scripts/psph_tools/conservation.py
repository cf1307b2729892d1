"""Reader for psph's OutputDir/conservation.txt (one row per step; docs/conservation.md)."""
import numpy as np


def load_conservation(path):
    """The table as a dict column name -> numpy array (names from the '# ...' first line)."""
    with open(path) as f:
        names = f.readline().lstrip("#").split()
    data = np.loadtxt(path, ndmin=2)
    return {name: data[:, k] for k, name in enumerate(names)}


def energy_error(path):
    """Relative change of the total energy from the first row to the last, (E - E0) / E0."""
    table = load_conservation(path)
    e = table["E_tot"]
    return (e[-1] - e[0]) / e[0]
