"""n^3 particle positions filling a periodic cube, on a cell-centred cubic lattice or a glass, and
the command-line options that choose between them (shared by the IC generators of uniform boxes:
make_sedov.py, make_turbulence.py)."""
from pathlib import Path

import numpy as np

from ics.lattice import cubic_lattice, wrap_into_box
from ics.make_glass import fill_with_glass

GLASS_BLOCK = 32  # cells per side of the glass block tiled into the box


def glass_positions(n, side, glass_options=None):
    """n^3 glass positions in the cube: the cached unit-cube glass of GLASS_BLOCK^3 points (n^3
    if n is not a multiple of GLASS_BLOCK) scaled to the box and tiled; glass_options are
    make_glass.glass's cache, psph and ranks."""
    block = GLASS_BLOCK if n % GLASS_BLOCK == 0 else n
    return fill_with_glass(0.0, side, n**3 / side**3, block**3, glass_options)


def layout_positions(layout, n, side, glass_options=None):
    """n^3 positions in the periodic cube [0, side)^3: the cell-centred lattice or a glass."""
    box = np.full(3, side)
    if layout == "glass":
        return wrap_into_box(glass_positions(n, side, glass_options), box)
    return wrap_into_box(cubic_lattice(n, (0.0, 0.0, 0.0), box), box)


def add_layout_arguments(parser):
    """--layout, --glass-cache, --psph."""
    parser.add_argument("--layout", choices=("lattice", "glass"), default="lattice",
                        help="cubic lattice, or the psph-made glass (cached; ics/make_glass.py)")
    parser.add_argument("--glass-cache", type=Path, help="glass cache directory (make_glass.py --cache)")
    parser.add_argument("--psph", type=Path, help="psph executable that settles a missing glass")


def glass_options(args):
    """make_glass.glass's options from the parsed add_layout_arguments."""
    return {"cache": args.glass_cache, "psph": args.psph}
