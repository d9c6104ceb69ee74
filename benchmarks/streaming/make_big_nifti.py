#!/usr/bin/python3
"""Writes a sparse NIfTI-1 file of N^3 uint8 samples (default 1500^3, 3.4 GB): a 352-byte header
and zeros but for a ball of value 200 in slab layers [N/2 - 8, N/2 + 8) (written), so that a
streamed interval volume has something to do. The file is sparse: it takes little disk space.

usage: make_big_nifti.py OUT.nii [N]
"""
import struct
import sys

out, n = sys.argv[1], int(sys.argv[2]) if len(sys.argv) > 2 else 1500
hdr = bytearray(348)
struct.pack_into("<i", hdr, 0, 348)                     # sizeof_hdr
struct.pack_into("<8h", hdr, 40, 3, n, n, n, 1, 1, 1, 1)  # dim
struct.pack_into("<h", hdr, 70, 2)                       # datatype: uint8
struct.pack_into("<h", hdr, 72, 8)                       # bitpix
struct.pack_into("<8f", hdr, 76, 1, 1, 1, 1, 1, 1, 1, 1)  # pixdim
struct.pack_into("<f", hdr, 108, 352.0)                  # vox_offset
struct.pack_into("<f", hdr, 112, 1.0)                    # scl_slope
hdr[344:348] = b"n+1\0"
with open(out, "wb") as f:
    f.write(hdr + b"\0" * 4)
    f.truncate(352 + n ** 3)
    c, r = n / 2, 8
    for k in range(n // 2 - r, n // 2 + r):
        layer = bytearray(n * n)
        dz = k - c
        for j in range(int(c - r), int(c + r) + 1):
            for i in range(int(c - r), int(c + r) + 1):
                if (i - c) ** 2 + (j - c) ** 2 + dz * dz <= r * r:
                    layer[i + n * j] = 200
        f.seek(352 + k * n * n)
        f.write(layer)
