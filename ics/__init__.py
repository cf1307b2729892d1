"""psph's initial-condition tools, a package: `from ics import make_sod`, `from ics.lattice import
bcc_lattice` with the repository root on the import path (and scripts/, for the psph_tools they
use, as scripts/suite and tests/python set it up).

Modules: lattice (cubic and BCC lattices, layouts), tiling (blocks tiled, stretched and cut into
regions), gadget_hdf5 and gadget_binary (IC writers), make_glass (a glass settled by psph, cached)
and the generators of the test problems, make_sod, make_sedov, make_kh, make_blob and
make_evrard (make_hernquist: an N-body halo). The generators and make_glass also run as
commands, `python ics/make_sod.py ...` (see command_path.py). docs/initial-conditions.md describes them.
"""
