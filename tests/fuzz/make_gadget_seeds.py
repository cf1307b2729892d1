"""Writes the seed corpus of fuzz_ic_gadget_binary: small valid GADGET binary IC files.

Usage: python3 make_gadget_seeds.py OUTDIR. Layout: GADGET-2 user guide (Springel 2005), sec. 6.4:
Fortran records (4-byte length, payload, length) holding a 256-byte header (npart int32[6],
massarr f8[6], time, redshift, flags, npartTotal uint32[6], ..., BoxSize f8 at byte 128,
npartTotalHighWord uint32[6] at 168, flag_entropy_instead_u at 192), then POS, VEL, ID, MASS
(when massarr[0] = 0) and U blocks; format 2 puts an 8-byte label record before each block.
"""
import struct
import sys
from pathlib import Path


def header(n, mass0, box, order):
    h = bytearray(256)
    struct.pack_into(order + "6i", h, 0, n, 0, 0, 0, 0, 0)
    struct.pack_into(order + "6d", h, 24, mass0, 0, 0, 0, 0, 0)
    struct.pack_into(order + "6I", h, 96, n, 0, 0, 0, 0, 0)
    struct.pack_into(order + "i", h, 124, 1)
    struct.pack_into(order + "d", h, 128, box)
    return bytes(h)


def record(payload, order):
    mark = struct.pack(order + "I", len(payload))
    return mark + payload + mark


def ic_file(n, order="<", real="f", idtype="I", mass0=0.0, format2=False, hsml=False):
    pos = [0.1 + 0.8 * i / n for i in range(n) for _ in range(3)]
    blocks = [("HEAD", header(n, mass0, 1.0, order)),
              ("POS ", struct.pack(order + f"{3 * n}{real}", *pos)),
              ("VEL ", struct.pack(order + f"{3 * n}{real}", *([0.0] * 3 * n))),
              ("ID  ", struct.pack(order + f"{n}{idtype}", *range(1, n + 1)))]
    if mass0 == 0.0:
        blocks.append(("MASS", struct.pack(order + f"{n}{real}", *([1.0 / n] * n))))
    blocks.append(("U   ", struct.pack(order + f"{n}{real}", *([1.5] * n))))
    if hsml:
        blocks.append(("HSML", struct.pack(order + f"{n}{real}", *([0.3] * n))))
    out = b""
    for name, payload in blocks:
        if format2:
            out += record(name.encode() + struct.pack(order + "i", len(payload) + 8), order)
        out += record(payload, order)
    return out


def main(outdir):
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    seeds = {
        "f1_float_id4.dat": ic_file(3),
        "f1_double_id8_swapped.dat": ic_file(2, order=">", real="d", idtype="Q"),
        "f1_masstable.dat": ic_file(2, mass0=0.5),
        "f2_float_hsml.dat": ic_file(2, format2=True, hsml=True),
        "f2_double_swapped.dat": ic_file(2, order=">", real="d", format2=True),
    }
    for name, data in seeds.items():
        (outdir / name).write_bytes(data)


if __name__ == "__main__":
    main(sys.argv[1])
