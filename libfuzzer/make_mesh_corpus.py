#!/usr/bin/env python3
"""Writes the seed corpus of fuzz_read_mesh into libfuzzer/corpus/fuzz_read_mesh/.

Each seed is one selector byte (fuzz_read_mesh.cpp: byte % 12 picks the reader) followed by a
small valid file: a tetrahedron or the surface of the unit cube in every mesh format and layout
the readers take, plus a few malformed ones. Deterministic; the corpus is committed; run this
after changing it:

    python3 libfuzzer/make_mesh_corpus.py
"""
import os
import shutil
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "corpus", "fuzz_read_mesh")
PICK = {
    "ply": 0,
    "obj": 1,
    "stl": 2,
    "vtk": 3,
    "vtu": 4,
    "vtp": 5,
    "msh": 6,
    "mesh": 7,
    "tet.vtu": 8,
    "tet.vtk": 9,
    "tet.msh": 10,
    "tet.mesh": 11,
}

TET = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0.5, 0.25, 1)]
CUBE = [(x, y, z) for z in (0, 1) for y in (0, 1) for x in (0, 1)]
QUADS = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
TRIS = [t for q in QUADS for t in ((q[0], q[1], q[2]), (q[0], q[2], q[3]))]


def fmt(v):
    return repr(float(v)) if v != int(v) else str(int(v))


def ply(enc):
    head = (
        "ply\nformat %s 1.0\nelement vertex 8\nproperty float x\nproperty float y\n"
        "property float z\nproperty double value\nelement face 6\n"
        "property list uchar int vertex_indices\nend_header\n" % enc
    ).encode()
    if enc == "ascii":
        body = "".join("%s %s %s %d\n" % (*map(fmt, p), i) for i, p in enumerate(CUBE))
        body += "".join("4 %d %d %d %d\n" % q for q in QUADS)
        return head + body.encode()
    e = "<" if enc == "binary_little_endian" else ">"
    body = b"".join(struct.pack(e + "fffd", *p, i) for i, p in enumerate(CUBE))
    body += b"".join(struct.pack(e + "Biiii", 4, *q) for q in QUADS)
    return head + body


def obj():
    s = "".join("v %s %s %s\n" % tuple(map(fmt, p)) for p in CUBE)
    s += "vt 0 0\nvn 0 0 1\nf 1/1/1 3/1/1 4/1/1 2/1/1\nf 5//1 6//1 8//1 7//1\nf -8 -7 -3 -4\n"
    return s.encode()


def stl(binary):
    if binary:
        s = b"binary cube".ljust(80, b" ") + struct.pack("<I", len(TRIS))
        for t in TRIS:
            s += struct.pack("<3f", 0, 0, 0) + b"".join(struct.pack("<3f", *CUBE[v]) for v in t)
            s += b"\0\0"
        return s
    s = "solid c\n"
    for t in TRIS:
        s += "facet normal 0 0 0\nouter loop\n"
        s += "".join("vertex %s %s %s\n" % tuple(map(fmt, CUBE[v])) for v in t)
        s += "endloop\nendfacet\n"
    return (s + "endsolid c\n").encode()


def vtk(version, binary, tet):
    pts, cells = (TET, [(0, 1, 2, 3)]) if tet else (CUBE, QUADS)
    s = (
        "# vtk DataFile Version %s\nx\n%s\nDATASET %s\nPOINTS %d float\n"
        % (
            version,
            "BINARY" if binary else "ASCII",
            "UNSTRUCTURED_GRID" if tet else "POLYDATA",
            len(pts),
        )
    ).encode()
    flat = [c for p in pts for c in p]
    s += (
        struct.pack(">%df" % len(flat), *flat)
        if binary
        else (" ".join(map(fmt, flat)) + "\n").encode()
    )
    key = "CELLS" if tet else "POLYGONS"
    conn = [v for c in cells for v in c]
    if version.startswith("5"):
        offs = [0]
        for c in cells:
            offs.append(offs[-1] + len(c))
        s += ("\n%s %d %d\nOFFSETS vtktypeint64\n" % (key, len(offs), len(conn))).encode()
        s += (
            struct.pack(">%dq" % len(offs), *offs)
            if binary
            else (" ".join(map(str, offs)) + "\n").encode()
        )
        s += b"\nCONNECTIVITY vtktypeint64\n"
        s += (
            struct.pack(">%dq" % len(conn), *conn)
            if binary
            else (" ".join(map(str, conn)) + "\n").encode()
        )
    else:
        legacy = [x for c in cells for x in (len(c),) + tuple(c)]
        s += ("\n%s %d %d\n" % (key, len(cells), len(legacy))).encode()
        s += (
            struct.pack(">%di" % len(legacy), *legacy)
            if binary
            else (" ".join(map(str, legacy)) + "\n").encode()
        )
    if tet:
        s += b"\nCELL_TYPES 1\n" + (struct.pack(">i", 10) if binary else b"10\n")
    s += ("\nPOINT_DATA %d\nSCALARS value float 1\nLOOKUP_TABLE default\n" % len(pts)).encode()
    vals = list(range(len(pts)))
    s += (
        struct.pack(">%df" % len(vals), *vals)
        if binary
        else (" ".join(map(str, vals)) + "\n").encode()
    )
    return s


def vtk_xml(kind, tet):
    pts, cells = (TET, [(0, 1, 2, 3)]) if tet else (CUBE, QUADS)
    arr = lambda t, n, v, c=1: (
        '<DataArray type="%s" Name="%s" NumberOfComponents="%d" format="ascii">%s'
        "</DataArray>\n" % (t, n, c, " ".join(map(str, v)))
    )
    offs, o = [], 0
    for c in cells:
        o += len(c)
        offs.append(o)
    conn = [v for c in cells for v in c]
    if kind == "vtu":
        cell_xml = (
            "<Cells>"
            + arr("Int32", "connectivity", conn)
            + arr("Int32", "offsets", offs)
            + arr("UInt8", "types", [10 if tet else 9] * len(cells))
            + "</Cells>\n"
        )
        piece = 'NumberOfPoints="%d" NumberOfCells="%d"' % (len(pts), len(cells))
        dtype = "UnstructuredGrid"
    else:
        cell_xml = (
            "<Polys>"
            + arr("Int64", "connectivity", conn)
            + arr("Int64", "offsets", offs)
            + "</Polys>\n"
        )
        piece = 'NumberOfPoints="%d" NumberOfPolys="%d"' % (len(pts), len(cells))
        dtype = "PolyData"
    body = (
        '<PointData Scalars="value">'
        + arr("Float64", "value", range(len(pts)))
        + "</PointData>\n"
        + "<Points>"
        + arr("Float32", "Points", [fmt(c) for p in pts for c in p], 3)
        + "</Points>\n"
        + cell_xml
    )
    return (
        '<?xml version="1.0"?>\n<VTKFile type="%s" version="0.1" byte_order="LittleEndian">\n<%s>\n'
        "<Piece %s>\n%s</Piece>\n</%s>\n</VTKFile>\n" % (dtype, dtype, piece, body, dtype)
    ).encode()


def msh(version, binary, tet):
    pts, cells, etype = (TET, [(0, 1, 2, 3)], 4) if tet else (CUBE, QUADS, 3)
    s = ("$MeshFormat\n%s %d 8\n" % (version, int(binary))).encode()
    if binary:
        s += struct.pack("<i", 1) + b"\n"
    s += b"$EndMeshFormat\n$Nodes\n"
    if version == "2.2":
        s += b"%d\n" % len(pts)
        for i, p in enumerate(pts):
            s += (
                struct.pack("<i3d", i + 1, *p)
                if binary
                else ("%d %s %s %s\n" % (i + 1, *map(fmt, p))).encode()
            )
        s += (b"\n" if binary else b"") + b"$EndNodes\n$Elements\n%d\n" % len(cells)
        if binary:
            s += struct.pack("<3i", etype, len(cells), 2)
        for e, c in enumerate(cells):
            if binary:
                s += struct.pack("<%di" % (3 + len(c)), e + 1, 0, 1, *[v + 1 for v in c])
            else:
                s += ("%d %d 2 0 1 %s\n" % (e + 1, etype, " ".join(str(v + 1) for v in c))).encode()
        s += (b"\n" if binary else b"") + b"$EndElements\n"
        return s
    n, m = len(pts), len(cells)
    if binary:
        s += struct.pack("<4Q", 1, n, 1, n) + struct.pack("<3iQ", 3, 1, 0, n)
        s += struct.pack("<%dQ" % n, *range(1, n + 1)) + b"".join(
            struct.pack("<3d", *p) for p in pts
        )
        s += (
            b"\n$EndNodes\n$Elements\n"
            + struct.pack("<4Q", 1, m, 1, m)
            + struct.pack("<3iQ", 3, 1, etype, m)
        )
        s += b"".join(
            struct.pack("<%dQ" % (1 + len(c)), e + 1, *[v + 1 for v in c])
            for e, c in enumerate(cells)
        )
        return s + b"\n$EndElements\n"
    s += ("1 %d 1 %d\n3 1 0 %d\n" % (n, n, n)).encode()
    s += "".join("%d\n" % (i + 1) for i in range(n)).encode()
    s += "".join("%s %s %s\n" % tuple(map(fmt, p)) for p in pts).encode()
    s += ("$EndNodes\n$Elements\n1 %d 1 %d\n3 1 %d %d\n" % (m, m, etype, m)).encode()
    s += "".join(
        "%d %s\n" % (e + 1, " ".join(str(v + 1) for v in c)) for e, c in enumerate(cells)
    ).encode()
    return s + b"$EndElements\n"


def medit(tet):
    pts, cells, key = (
        (TET, [(0, 1, 2, 3)], "Tetrahedra") if tet else (CUBE, QUADS, "Quadrilaterals")
    )
    s = "MeshVersionFormatted 2\nDimension 3\nVertices\n%d\n" % len(pts)
    s += "".join("%s %s %s 0\n" % tuple(map(fmt, p)) for p in pts)
    s += "Triangles\n1\n1 2 3 0\n%s\n%d\n" % (key, len(cells))
    s += "".join("%s 1\n" % " ".join(str(v + 1) for v in c) for c in cells)
    return (s + "End\n").encode()


def seeds():
    yield "ply_ascii", "ply", ply("ascii")
    yield "ply_le", "ply", ply("binary_little_endian")
    yield "ply_be", "ply", ply("binary_big_endian")
    yield "obj", "obj", obj()
    yield "stl_ascii", "stl", stl(False)
    yield "stl_binary", "stl", stl(True)
    for version in ("4.2", "5.1"):
        for binary in (False, True):
            tag = "%s_%s" % (version.replace(".", ""), "bin" if binary else "ascii")
            yield "vtk_poly_" + tag, "vtk", vtk(version, binary, False)
            yield "vtk_ug_" + tag, "tet.vtk", vtk(version, binary, True)
    yield "vtu_quads", "vtu", vtk_xml("vtu", False)
    yield "vtu_tet", "tet.vtu", vtk_xml("vtu", True)
    yield "vtp_quads", "vtp", vtk_xml("vtp", False)
    for version in ("2.2", "4.1"):
        for binary in (False, True):
            tag = "%s_%s" % (version.replace(".", ""), "bin" if binary else "ascii")
            yield "msh_quads_" + tag, "msh", msh(version, binary, False)
            yield "msh_tet_" + tag, "tet.msh", msh(version, binary, True)
    yield "medit_quads", "mesh", medit(False)
    yield "medit_tet", "tet.mesh", medit(True)
    # malformed: a huge count, an out-of-range index, an empty mesh
    yield "bad_ply_count", "ply", ply("ascii").replace(
        b"element vertex 8", b"element vertex 99999999999"
    )
    yield "bad_obj_index", "obj", b"v 0 0 0\nv 1 0 0\nf 1 2 9\n"
    yield "bad_msh_empty", "tet.msh", msh("2.2", False, False)


def main():
    shutil.rmtree(OUT, ignore_errors=True)
    os.makedirs(OUT)
    for name, kind, data in seeds():
        with open(os.path.join(OUT, name), "wb") as f:
            f.write(bytes([PICK[kind]]) + data)


if __name__ == "__main__":
    main()
