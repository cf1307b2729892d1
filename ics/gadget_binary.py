"""Write gas initial conditions as a GADGET binary file (format 1 or 2), which psph also reads.

A file is a sequence of Fortran unformatted records (4-byte length, payload, the same length):
the 256-byte header (npart[6] int32, massarr[6] f8, time, redshift f8, flag_sfr, flag_feedback
int32, npartTotal[6] uint32, flag_cooling, num_files int32, BoxSize, Omega0, OmegaLambda,
HubbleParam f8, flag_stellarage, flag_metals int32, npartTotalHighWord[6] uint32,
flag_entropy_instead_u int32, padding), then the blocks POS, VEL, ID, MASS (when the masses
differ; else MassTable[0]) and U. Format 2 puts an 8-byte label record ("NAME" and the next
block's length + 8) before every block (GADGET-2 user guide, section 6.4).
"""

import numpy as np

HEADER_BYTES = 256


def _record(data, byteorder):
    """One Fortran record: the length of data (uint32 in byteorder), data, the length again."""
    length = np.array([len(data)], np.dtype("u4").newbyteorder(byteorder)).tobytes()
    return length + data + length


def _header(n, box, mass_table0, time, byteorder):
    """The 256-byte header for n gas particles."""
    i4, u4, f8 = (np.dtype(t).newbyteorder(byteorder) for t in ("i4", "u4", "f8"))
    parts = [np.array([n, 0, 0, 0, 0, 0], i4), np.array([mass_table0, 0, 0, 0, 0, 0], f8),
             np.array([time, 0.0], f8), np.zeros(2, i4), np.array([n, 0, 0, 0, 0, 0], u4),
             np.array([0, 1], i4), np.array([box, 0.0, 0.0, 1.0], f8), np.zeros(2, i4),
             np.zeros(6, u4), np.zeros(1, i4)]
    data = b"".join(p.tobytes() for p in parts)
    return data + bytes(HEADER_BYTES - len(data))


def write_gadget_binary(path, pos, vel, mass, u, box, ids=None, fmt=1, real="f4", id_type="u4",
                        byteorder="<", time=0.0):
    """Write a gas-only GADGET binary IC file.

    pos, vel: (N, 3); mass: (N,) or a scalar (then MassTable[0], no MASS block); u: (N,);
    box: cube side (0: no box); ids: default 1..N; fmt 1 or 2; real "f4" or "f8"; id_type "u4"
    or "u8"; byteorder "<" or ">". Returns N."""
    pos = np.asarray(pos, dtype=float)
    n = pos.shape[0]
    ids = np.arange(1, n + 1) if ids is None else np.asarray(ids)
    scalar_mass = np.ndim(mass) == 0
    real_t, id_t = np.dtype(real).newbyteorder(byteorder), np.dtype(id_type).newbyteorder(byteorder)
    blocks = [("HEAD", _header(n, box, float(mass) if scalar_mass else 0.0, time, byteorder)),
              ("POS", pos.astype(real_t).tobytes()), ("VEL", np.asarray(vel).astype(real_t).tobytes()),
              ("ID", ids.astype(id_t).tobytes())]
    if not scalar_mass:
        blocks.append(("MASS", np.asarray(mass).astype(real_t).tobytes()))
    blocks.append(("U", np.asarray(u).astype(real_t).tobytes()))
    next_length = np.dtype("u4").newbyteorder(byteorder)
    with open(path, "wb") as f:
        for name, data in blocks:
            if fmt == 2:
                label = name.ljust(4).encode() + np.array([len(data) + 8], next_length).tobytes()
                f.write(_record(label, byteorder))
            f.write(_record(data, byteorder))
    return n
