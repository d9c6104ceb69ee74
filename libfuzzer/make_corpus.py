#!/usr/bin/env python3
"""Writes the seed corpora of the libFuzzer harnesses into libfuzzer/corpus/<harness>/.

Small valid files (a 3x2x2 volume, every format's main layouts, encodings and sample types) plus a
few malformed ones, so that the fuzzers start inside each format. Deterministic: re-running it
rewrites identical files. The corpora are committed; run this after changing it:

    python3 libfuzzer/make_corpus.py
"""
import base64
import gzip
import os
import shutil
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "corpus")
SEP = b"%%DATA%%\n"  # reader_harness.h: header before, detached data.raw after

DIMS = (3, 2, 2)
N = DIMS[0] * DIMS[1] * DIMS[2]
VALUES = [float(i % 5) - 2.0 for i in range(N)]

TYPES = {  # name: (struct code, NIfTI datatype, NRRD type, MetaImage type, VTK type)
    "uint8": ("B", 2, "uchar", "MET_UCHAR", "UInt8"),
    "int8": ("b", 256, "signed char", "MET_CHAR", "Int8"),
    "int16": ("h", 4, "short", "MET_SHORT", "Int16"),
    "uint16": ("H", 512, "ushort", "MET_USHORT", "UInt16"),
    "int32": ("i", 8, "int", "MET_INT", "Int32"),
    "uint32": ("I", 768, "uint", "MET_UINT", "UInt32"),
    "float32": ("f", 16, "float", "MET_FLOAT", "Float32"),
    "float64": ("d", 64, "double", "MET_DOUBLE", "Float64"),
}


def samples(type_name, big=False, values=VALUES):
    code = TYPES[type_name][0]
    unsigned = code in "BHI"
    vals = [(v + 2 if unsigned else v) for v in values]
    if code in "fd":
        return struct.pack((">" if big else "<") + code * len(vals), *vals)
    return struct.pack((">" if big else "<") + code * len(vals), *[int(v) for v in vals])


def put(harness, name, data):
    d = os.path.join(OUT, harness)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data)


def gz(data):
    return gzip.compress(data, mtime=0)


# ---------------------------------------------------------------- NIfTI-1
def nifti(type_name, big=False, vox_offset=352.0, ndim=3, dims=DIMS, slope=0.0, inter=0.0,
          sform=0, qform=0, magic=b"n+1\0", extension=b""):
    e = ">" if big else "<"
    h = bytearray(348)
    struct.pack_into(e + "i", h, 0, 348)
    dim = [ndim] + list(dims) + [1] * (7 - len(dims))
    struct.pack_into(e + "8h", h, 40, *dim)
    struct.pack_into(e + "h", h, 70, TYPES[type_name][1])
    struct.pack_into(e + "h", h, 72, 8 * struct.calcsize(TYPES[type_name][0]))
    struct.pack_into(e + "8f", h, 76, 1.0, 0.5, 1.0, 2.0, 1, 1, 1, 1)
    struct.pack_into(e + "f", h, 108, vox_offset)
    struct.pack_into(e + "ff", h, 112, slope, inter)
    struct.pack_into(e + "hh", h, 252, qform, sform)
    struct.pack_into(e + "fff", h, 268, 1.5, 2.5, 3.5)  # qoffset
    struct.pack_into(e + "4f", h, 280, 1, 0, 0, -1.0)
    struct.pack_into(e + "4f", h, 296, 0, 1, 0, -2.0)
    struct.pack_into(e + "4f", h, 312, 0, 0, 1, -3.0)
    h[344:348] = magic
    pad = bytes(4) if not extension else extension
    body = bytes(h) + pad
    body += bytes(max(0, int(vox_offset) - len(body)))
    return body + samples(type_name, big)


def make_nifti():
    H = "fuzz_read_nifti"
    for t in TYPES:
        put(H, f"le_{t}.nii", nifti(t))
    put(H, "be_int16.nii", nifti("int16", big=True))
    put(H, "be_float64.nii", nifti("float64", big=True))
    put(H, "gzip_float32.nii", gz(nifti("float32")))
    put(H, "gzip_two_members.nii", gz(nifti("uint8")[:200]) + gz(nifti("uint8")[200:]))
    put(H, "scaled.nii", nifti("int16", slope=0.5, inter=-1.0))
    put(H, "sform.nii", nifti("uint8", sform=1))
    put(H, "qform.nii", nifti("uint8", qform=1))
    put(H, "vox_offset_0.nii", nifti("uint8", vox_offset=0.0))
    put(H, "extension.nii", nifti("uint8", vox_offset=368.0,
                                  extension=b"\1\0\0\0" + struct.pack("<ii", 16, 4) + bytes(8)))
    put(H, "ndim5.nii", nifti("uint8", ndim=5, dims=DIMS + (1, 1)))
    put(H, "ndim1.nii", nifti("uint8", ndim=1, dims=(12,)))
    put(H, "bad_magic_ni1.nii", nifti("uint8", magic=b"ni1\0"))
    put(H, "truncated.nii", nifti("float64")[:-5])
    put(H, "short.nii", b"\x5c\x01\x00\x00n+1")


# ---------------------------------------------------------------- NRRD
def nrrd_header(type_name, encoding="raw", endian="little", extra=""):
    return ("NRRD0004\n# a comment\n"
            f"type: {TYPES[type_name][2]}\ndimension: 3\nsizes: {DIMS[0]} {DIMS[1]} {DIMS[2]}\n"
            f"encoding: {encoding}\nendian: {endian}\n" + extra).encode()


def make_nrrd():
    H = "fuzz_read_nrrd"
    for t in TYPES:
        put(H, f"raw_{t}.nrrd", nrrd_header(t) + b"\n" + samples(t))
    put(H, "raw_big_int32.nrrd", nrrd_header("int32", endian="big") + b"\n" + samples("int32", True))
    put(H, "gzip_float32.nrrd", nrrd_header("float32", "gzip") + b"\n" + gz(samples("float32")))
    put(H, "ascii.nrrd", nrrd_header("float64", "ascii") + b"\n" + " ".join(repr(v) for v in VALUES).encode() + b"\n")
    put(H, "ascii_short.nrrd", nrrd_header("int16", "text") + b"\n"
        + "\n".join(str(int(v)) for v in VALUES).encode())
    put(H, "space.nrrd", nrrd_header("uint8", extra="space: left-posterior-superior\n"
                                     "space directions: (0.5,0,0) (0,1,0) (0,0,2)\n"
                                     "space origin: (1,2,3)\nkinds: domain domain domain\n"
                                     "key:=value\n") + b"\n" + samples("uint8"))
    put(H, "spacings.nrrd", nrrd_header("uint8", extra="spacings: 0.5 nan 2\n") + b"\n" + samples("uint8"))
    put(H, "crlf.nrrd", nrrd_header("uint8").replace(b"\n", b"\r\n") + b"\r\n" + samples("uint8"))
    put(H, "byte_skip.nrrd", nrrd_header("uint8", extra="byte skip: 4\n") + b"\nxxxx" + samples("uint8"))
    put(H, "byte_skip_minus1.nrrd", nrrd_header("uint8", extra="byte skip: -1\n") + b"\nxyz" + samples("uint8"))
    put(H, "line_skip.nrrd", nrrd_header("uint8", extra="line skip: 2\n") + b"\na\nb\n" + samples("uint8"))
    put(H, "detached.nhdr", nrrd_header("int16", extra="data file: data.raw\n") + SEP + samples("int16"))
    put(H, "detached_gzip.nhdr", nrrd_header("float64", "gzip", extra="datafile: data.raw\n")
        + SEP + gz(samples("float64")))
    put(H, "detached_missing.nhdr", nrrd_header("uint8", extra="data file: data.raw\n"))
    put(H, "four_d.nrrd", nrrd_header("uint8").replace(b"dimension: 3", b"dimension: 4")
        .replace(b"sizes: 3 2 2", b"sizes: 3 2 2 1") + b"\n" + samples("uint8"))
    put(H, "bzip2.nrrd", nrrd_header("uint8", "bzip2") + b"\n" + samples("uint8"))
    put(H, "truncated.nrrd", nrrd_header("float32") + b"\n" + samples("float32")[:-3])


# ---------------------------------------------------------------- MetaImage
def mha_header(type_name, extra="", data_file="LOCAL", big=False):
    return ("ObjectType = Image\nNDims = 3\n"
            f"DimSize = {DIMS[0]} {DIMS[1]} {DIMS[2]}\nElementType = {TYPES[type_name][3]}\n"
            "ElementSpacing = 0.5 1 2\nOffset = 1 2 3\n"
            f"BinaryDataByteOrderMSB = {'True' if big else 'False'}\n" + extra +
            f"ElementDataFile = {data_file}\n").encode()


def make_metaimage():
    H = "fuzz_read_metaimage"
    for t in TYPES:
        put(H, f"local_{t}.mha", mha_header(t) + samples(t))
    put(H, "big_uint16.mha", mha_header("uint16", big=True) + samples("uint16", True))
    z = zlib.compress(samples("float32"))
    put(H, "compressed.mha", mha_header("float32", f"CompressedData = True\nCompressedDataSize = {len(z)}\n") + z)
    put(H, "compressed_nosize.mha", mha_header("int16", "CompressedData = True\n") + zlib.compress(samples("int16")))
    put(H, "ascii.mha", mha_header("float64", "BinaryData = False\n")
        + " ".join(repr(v) for v in VALUES).encode())
    put(H, "detached.mhd", mha_header("int16", data_file="data.raw") + SEP + samples("int16"))
    put(H, "detached_header_size.mhd", mha_header("uint8", "HeaderSize = 5\n", data_file="data.raw")
        + SEP + b"hdr!!" + samples("uint8"))
    put(H, "detached_header_minus1.mhd", mha_header("uint8", "HeaderSize = -1\n", data_file="data.raw")
        + SEP + b"junk" + samples("uint8"))
    put(H, "element_size_origin.mha", mha_header("uint8").replace(b"ElementSpacing", b"ElementSize")
        .replace(b"Offset", b"Origin") + samples("uint8"))
    put(H, "ndims4.mha", mha_header("uint8").replace(b"NDims = 3", b"NDims = 4")
        .replace(b"DimSize = 3 2 2", b"DimSize = 3 2 2 1").replace(b"ElementSpacing = 0.5 1 2", b"ElementSpacing = 0.5 1 2 1")
        .replace(b"Offset = 1 2 3", b"Offset = 1 2 3 0") + samples("uint8"))
    put(H, "list.mhd", mha_header("uint8", data_file="LIST"))
    put(H, "truncated.mha", mha_header("float64") + samples("float64")[:-1])


# ---------------------------------------------------------------- VTK ImageData
def vti(type_name, fmt="ascii", compress=False, header64=False, big=False, appended_encoding="raw"):
    vtype = TYPES[type_name][4]
    raw = samples(type_name, big)
    hcode = ("Q" if header64 else "I")
    e = ">" if big else "<"
    def block(data):
        if not compress:
            return struct.pack(e + hcode, len(data)) + data
        c = zlib.compress(data)
        return struct.pack(e + hcode * 4, 1, len(data), len(data), len(c)) + c
    attrs = ['type="ImageData"', 'version="1.0"',
             f'byte_order="{"BigEndian" if big else "LittleEndian"}"',
             f'header_type="{"UInt64" if header64 else "UInt32"}"']
    if compress:
        attrs.append('compressor="vtkZLibDataCompressor"')
    ext = f"0 {DIMS[0]-1} 0 {DIMS[1]-1} 0 {DIMS[2]-1}"
    head = ('<?xml version="1.0"?>\n<!-- a comment -->\n<VTKFile ' + " ".join(attrs) + '>\n'
            f'  <ImageData WholeExtent="{ext}" Origin="1 2 3" Spacing="0.5 1 2" Direction="1 0 0 0 1 0 0 0 1">\n'
            f'    <Piece Extent="{ext}">\n      <PointData Scalars="f">\n')
    tail = '      </PointData>\n      <CellData>\n      </CellData>\n    </Piece>\n  </ImageData>\n'
    if fmt == "ascii":
        text = " ".join(str(int(v + 2)) if TYPES[type_name][0] in "BHI" else
                        (repr(v) if TYPES[type_name][0] in "fd" else str(int(v))) for v in VALUES)
        arr = f"        <DataArray type=\"{vtype}\" Name=\"f\" format=\"ascii\">\n          {text}\n        </DataArray>\n"
        return (head + arr + tail + "</VTKFile>\n").encode()
    if fmt == "binary":
        b = base64.b64encode(block(raw)).decode()
        arr = f"        <DataArray type=\"{vtype}\" Name=\"f\" format=\"binary\">\n          {b}\n        </DataArray>\n"
        return (head + arr + tail + "</VTKFile>\n").encode()
    arr = (f"        <DataArray type=\"Float32\" Name=\"other\" format=\"appended\" offset=\"0\"/>\n"
           f"        <DataArray type=\"{vtype}\" Name=\"f\" format=\"appended\" offset=\"OFF\"/>\n")
    other = block(samples("float32", big))
    data = block(raw)
    if appended_encoding == "base64":
        other_enc, data_enc = base64.b64encode(other), base64.b64encode(data)
    else:
        other_enc, data_enc = other, data
    arr = arr.replace("OFF", str(len(other_enc)))
    return ((head + arr + tail).encode() + f'  <AppendedData encoding="{appended_encoding}">\n   _'.encode()
            + other_enc + data_enc + b"\n  </AppendedData>\n</VTKFile>\n")


def make_vti():
    H = "fuzz_read_vti"
    for t in TYPES:
        put(H, f"ascii_{t}.vti", vti(t))
    put(H, "binary_float32.vti", vti("float32", "binary"))
    put(H, "binary_zlib_int16.vti", vti("int16", "binary", compress=True))
    put(H, "binary_uint64_header.vti", vti("float64", "binary", header64=True))
    put(H, "appended_raw.vti", vti("int16", "appended"))
    put(H, "appended_raw_zlib.vti", vti("float32", "appended", compress=True))
    put(H, "appended_base64.vti", vti("uint16", "appended", appended_encoding="base64"))
    put(H, "appended_big_endian.vti", vti("int32", "appended", big=True, header64=True))
    put(H, "two_pieces.vti", vti("uint8").replace(b"    </Piece>\n", b"    </Piece>\n    <Piece Extent=\"0 0 0 0 0 0\"></Piece>\n"))
    put(H, "lz4.vti", vti("float32", "binary").replace(b'header_type="UInt32"', b'header_type="UInt32" compressor="vtkLZ4DataCompressor"'))
    put(H, "truncated.vti", vti("float64", "appended")[:-40])


# ---------------------------------------------------------------- cells
def make_cells():
    H = "fuzz_cell_oracle"
    def raw(name, vals):
        put(H, name, b"\0" + struct.pack("<8d", *vals))
    def ints(name, vals):
        put(H, name, b"\1" + struct.pack("<8b", *vals))
    def decimals(name, vals):  # tenths
        put(H, name, b"\2" + struct.pack("<8h", *[round(v * 10) for v in vals]))
    raw("sohn_example.raw", [1, -1.1, -1.2, -1.3, -1.4, -1.5, -1.6, 1.05])
    raw("case_v.raw", [10, -1.1, -1.2, -1.3, -1.4, -1.5, -1.6, 10.5])
    raw("uniform_a.raw", [0.37, -0.82, 0.15, 0.66, -0.41, 0.93, -0.27, 0.08])
    raw("tiny_magnitudes.raw", [1e-300, -1e-300, 2e-300, -3e-300, 4e-300, -5e-300, 6e-300, -7e-300])
    raw("f10_overflow.raw", [1.7976931348623157e308, -1.7976931348623157e308, 1, 2, 3, 4, 5, 6])
    raw("nan.raw", [float("nan"), 0, 0, 0, 0, 0, 0, 0])
    raw("inf.raw", [float("inf"), -1, 1, -1, 1, -1, 1, -1])
    ints("f11_edge_tie.int", [8, -9, 2, -7, 7, -7, 7, 8])
    ints("checker.int", [1, -1, -1, 1, -1, 1, 1, -1])
    ints("plateau.int", [0, 0, 0, 0, 1, -1, -1, 1])
    ints("constant.int", [3, 3, 3, 3, 3, 3, 3, 3])
    decimals("f7_case_iv_tie.dec", [0.7, 0, -0.3, 0.8, -0.6, 0.1, 0.4, -0.1])
    decimals("f5_case_ii_tie.dec", [0.8, 0.3, -0.1, 0.6, 0.2, 0.5, 0.1, -0.3])
    decimals("f8_body_near_face.dec", [-0.9, 0, 0.9, -0.3, 0.6, -0.4, 0.3, 0.5])
    decimals("f9_case_v_ties.dec", [0.1, 0.7, 0.3, -0.6, 0.2, -0.4, 0, 0.9])


if __name__ == "__main__":
    if os.path.isdir(OUT):
        for h in os.listdir(OUT):
            shutil.rmtree(os.path.join(OUT, h))
    make_nifti()
    make_nrrd()
    make_metaimage()
    make_vti()
    make_cells()
    for h in sorted(os.listdir(OUT)):
        print(f"{h}: {len(os.listdir(os.path.join(OUT, h)))} files")
