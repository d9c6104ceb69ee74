#!/usr/bin/python3
"""A block of a volume, as tptd's .nrrd of doubles, for audits that cannot afford the whole volume.

    crop_volume.py VOLUME_ARGS --block N[,NY,NZ] [--at I,J,K] -o OUT.nrrd [--dump PATH]

VOLUME_ARGS are tptd's (see peer_meshes.py). The volume is read by tptd's own reader
(tptd_audit_dump_volume); the block of N x NY x NZ samples starts at grid index (I, J, K)
(default: centred, (dims - N) // 2 per axis). The samples are copied exactly (doubles), the
spacing is kept and the origin becomes origin + spacing * (I, J, K), so the block's world
coordinates are those of the same samples in the whole volume. Prints the block's start index.
"""
import argparse
import os
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import peer_meshes  # noqa: E402  (volume arguments and the .nrrd reader)


def write_tptd_nrrd(path, dims, spacing, origin, values):
    """The header tptd's io::write_volume writes; repr() gives round-trip decimals."""
    header = (
        "NRRD0004\ntype: double\ndimension: 3\nsizes: %d %d %d\nencoding: raw\nendian: little\n"
        "spacings: %r %r %r\nspace dimension: 3\nspace origin: (%r,%r,%r)\n\n"
        % (tuple(dims) + tuple(spacing) + tuple(origin))
    )
    tmp = path + ".tmp"
    with open(tmp, "wb") as f:
        f.write(header.encode())
        f.write(np.ascontiguousarray(values, dtype="<f8").tobytes())
    os.replace(tmp, path)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    peer_meshes.add_volume_arguments(p)
    p.add_argument("--block", required=True)
    p.add_argument("--at")
    p.add_argument("-o", dest="out", required=True)
    p.add_argument("--dump")
    a = p.parse_args()
    if bool(a.input) == bool(a.synthetic):
        p.error("give exactly one of INPUT or --synthetic NAME")
    with tempfile.TemporaryDirectory() as work:
        dims, spacing, origin, values = peer_meshes.dump_volume(a, work)
    block = [int(x) for x in a.block.split(",")]
    block = block * 3 if len(block) == 1 else block
    at = [int(x) for x in a.at.split(",")] if a.at else [(d - b) // 2 for d, b in zip(dims, block)]
    if len(block) != 3 or len(at) != 3 or any(
        b < 2 or s < 0 or s + b > d for b, s, d in zip(block, at, dims)
    ):
        p.error("block %s at %s does not fit dims %s" % (block, at, dims))
    grid = values.reshape(dims[2], dims[1], dims[0])  # x fastest
    sub = grid[at[2] : at[2] + block[2], at[1] : at[1] + block[1], at[0] : at[0] + block[0]]
    new_origin = [o + s * i for o, s, i in zip(origin, spacing, at)]
    write_tptd_nrrd(a.out, block, spacing, new_origin, sub.ravel())
    print("%d,%d,%d" % tuple(at))
    return 0


if __name__ == "__main__":
    sys.exit(main())
