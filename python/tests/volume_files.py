"""Volume files written by hand (independently of tptd) in every format the CLI reads, and the
sample volume they hold."""
import gzip
import struct

import numpy as np


def sample_volume(shape=(7, 6, 5), seed=3):
    """Small integer samples (exact in every sample type), shape (nz, ny, nx), a[z, y, x]."""
    rng = np.random.default_rng(seed)
    return rng.integers(-100, 100, size=shape).astype(np.int16)


SPACING = (1.0, 2.0, 3.0)
ORIGIN = (0.5, 0.0, -1.0)


def write_raw(path, a):
    """Samples x fastest: the C order of a[z, y, x]."""
    path.write_bytes(np.ascontiguousarray(a).astype("<i2").tobytes())


def write_nrrd(path, a):
    nz, ny, nx = a.shape
    header = (
        "NRRD0004\ntype: short\ndimension: 3\n"
        f"sizes: {nx} {ny} {nz}\nspacings: {SPACING[0]} {SPACING[1]} {SPACING[2]}\n"
        f"space dimension: 3\nspace origin: ({ORIGIN[0]},{ORIGIN[1]},{ORIGIN[2]})\n"
        "endian: little\nencoding: raw\n\n"
    )
    path.write_bytes(header.encode() + a.astype("<i2").tobytes())


def write_metaimage(path, a):
    nz, ny, nx = a.shape
    header = (
        "ObjectType = Image\nNDims = 3\n"
        f"DimSize = {nx} {ny} {nz}\nElementSpacing = {SPACING[0]} {SPACING[1]} {SPACING[2]}\n"
        f"Offset = {ORIGIN[0]} {ORIGIN[1]} {ORIGIN[2]}\nElementType = MET_SHORT\n"
        "BinaryDataByteOrderMSB = False\nElementDataFile = LOCAL\n"
    )
    path.write_bytes(header.encode() + a.astype("<i2").tobytes())


def nifti_bytes(a):
    """A single-file NIfTI-1 (348-byte header, 4 bytes of extension flags, the samples)."""
    nz, ny, nx = a.shape
    h = bytearray(348)
    struct.pack_into("<i", h, 0, 348)
    struct.pack_into("<8h", h, 40, 3, nx, ny, nz, 1, 1, 1, 1)
    struct.pack_into("<hh", h, 70, 4, 16)  # datatype int16, bitpix
    struct.pack_into("<8f", h, 76, 1, *SPACING, 1, 1, 1, 1)
    struct.pack_into("<f", h, 108, 352)  # vox_offset
    struct.pack_into("<hh", h, 252, 1, 0)  # qform_code 1, sform_code 0
    struct.pack_into("<3f", h, 268, *ORIGIN)  # qoffset_x, y, z
    h[344:348] = b"n+1\0"
    return bytes(h) + bytes(4) + a.astype("<i2").tobytes()


def write_nifti(path, a):
    path.write_bytes(nifti_bytes(a))


def write_nifti_gz(path, a):
    path.write_bytes(gzip.compress(nifti_bytes(a)))


def write_vti(path, a):
    nz, ny, nx = a.shape
    extent = f"0 {nx - 1} 0 {ny - 1} 0 {nz - 1}"
    samples = " ".join(str(int(v)) for v in np.ascontiguousarray(a).ravel())
    path.write_text(
        '<?xml version="1.0"?>\n'
        '<VTKFile type="ImageData" version="0.1" byte_order="LittleEndian">\n'
        f'<ImageData WholeExtent="{extent}" Origin="{" ".join(map(str, ORIGIN))}" '
        f'Spacing="{" ".join(map(str, SPACING))}">\n'
        f'<Piece Extent="{extent}"><PointData Scalars="v">\n'
        f'<DataArray type="Int16" Name="v" format="ascii">{samples}</DataArray>\n'
        "</PointData><CellData></CellData></Piece></ImageData></VTKFile>\n"
    )


# extension -> writer; each file holds the samples of a with SPACING and ORIGIN.
VOLUME_WRITERS = {
    ".nrrd": write_nrrd,
    ".mha": write_metaimage,
    ".nii": write_nifti,
    ".nii.gz": write_nifti_gz,
    ".vti": write_vti,
}
