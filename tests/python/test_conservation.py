"""psph_tools.conservation reads the conservation log by its header names."""
import numpy as np

from psph_tools.conservation import energy_error, load_conservation


def test_columns_by_name_and_energy_error(tmp_path):
    path = tmp_path / "conservation.txt"
    rows = np.array([[0.0, 2.0, 1.0, 1.0], [0.1, 2.002, 0.5, 1.502]])
    with open(path, "w") as f:
        f.write("# time E_tot E_kin E_th\n")
        np.savetxt(f, rows)
    table = load_conservation(path)
    assert list(table) == ["time", "E_tot", "E_kin", "E_th"]
    np.testing.assert_array_equal(table["E_kin"], rows[:, 2])
    # (2.002 - 2) / 2 = 1e-3, exact up to the decimal round trip of the numbers (~1e-16).
    assert abs(energy_error(path) - 1e-3) < 1e-12
