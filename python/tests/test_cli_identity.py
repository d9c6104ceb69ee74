"""The module against the CLI on the same file: identical meshes (byte for byte in every output
format), identical stats, whatever the array's dtype, memory order or strides."""
import json

import numpy as np
import pytest

import tptd
from volume_files import ORIGIN, SPACING, VOLUME_WRITERS, sample_volume, write_raw

ALPHA, BETA = -20.5, 30.5


def cli_stats(stdout):
    """`--stats json`, with the strings "inf"/"-inf" as floats (the module gives floats)."""
    d = json.loads(stdout)
    for k in ("alpha", "beta"):
        if isinstance(d.get(k), str):
            d[k] = float(d[k])
    return d


def comparable(stats):
    """The stats without what differs by construction: the input's name, timings, output."""
    return {k: v for k, v in stats.items() if k not in ("input", "seconds", "output")}


@pytest.fixture()
def raw_file(tmp_path):
    a = sample_volume()
    path = tmp_path / "v.raw"
    write_raw(path, a)
    nz, ny, nx = a.shape
    args = [path, "--dims", f"{nx},{ny},{nz}", "--type", "int16", "--spacing", "1,2,3"]
    return a, args


# The same samples in other layouts: dtype, Fortran order, a strided view into a larger array.
def layouts(a):
    big = np.zeros((a.shape[0] * 2, a.shape[1], a.shape[2] * 3), dtype=np.float32)
    big[::2, :, ::3] = a
    return {
        "int16 C": a,
        "float64 Fortran": np.asfortranarray(a.astype(np.float64)),
        "float32 strided view": big[::2, :, ::3],
        "int32 Fortran": np.ascontiguousarray(a.astype(np.int32).T).T,
    }


@pytest.mark.parametrize("layout", list(layouts(sample_volume())))
@pytest.mark.parametrize("scheme", ["tptd", "ctd", "5fold"])
def test_interval_volume_is_the_cli_mesh(cli, raw_file, tmp_path, layout, scheme):
    a, args = raw_file
    b = layouts(a)[layout]
    assert np.array_equal(b, a)
    out = tmp_path / "cli.vtu"
    p = cli("intervol", *args, "--alpha", ALPHA, "--beta", BETA, "--scheme", scheme,
            "--threads", 2, "-o", out, "--stats", "json")
    m = tptd.interval_volume(b, ALPHA, BETA, scheme=scheme, spacing=SPACING, threads=2)
    tptd.write(m, tmp_path / "py.vtu")
    assert (tmp_path / "py.vtu").read_bytes() == out.read_bytes()
    assert comparable(m.stats) == comparable(cli_stats(p.stdout))
    assert m.stats["input"] == "array"


@pytest.mark.parametrize("ext", [".msh", ".mesh"])
def test_every_tet_format_is_the_cli_file(cli, raw_file, tmp_path, ext):
    a, args = raw_file
    m = tptd.interval_volume(a, ALPHA, BETA, spacing=SPACING)
    for msh22 in ([False, True] if ext == ".msh" else [False]):
        out = tmp_path / f"cli{ext}"
        cli("intervol", *args, "--alpha", ALPHA, "--beta", BETA, "-o", out, "--stats", "none",
            *(["--msh22"] if msh22 else []))
        tptd.write(m, tmp_path / f"py{ext}", msh22=msh22)
        assert (tmp_path / f"py{ext}").read_bytes() == out.read_bytes()


def test_compressed_vtu_is_the_cli_file(cli, raw_file, tmp_path):
    a, args = raw_file
    out = tmp_path / "cli.vtu"
    cli("intervol", *args, "--alpha", ALPHA, "--beta", BETA, "-o", out, "--compress",
        "--stats", "none")
    m = tptd.interval_volume(a, ALPHA, BETA, spacing=SPACING)
    for threads in (1, 3):
        tptd.write(m, tmp_path / "py.vtu", compress=True, threads=threads)
        assert (tmp_path / "py.vtu").read_bytes() == out.read_bytes()
    tptd.write(m, tmp_path / "plain.vtu")
    assert (tmp_path / "plain.vtu").read_bytes() != out.read_bytes()
    with pytest.raises(ValueError, match="^compress needs a .vtu output$"):
        tptd.write(m, tmp_path / "m.msh", compress=True)


@pytest.mark.parametrize("ext", [".ply", ".obj"])
@pytest.mark.parametrize("scheme", ["tptd", "std"])
def test_isosurface_is_the_cli_surface(cli, raw_file, tmp_path, ext, scheme):
    a, args = raw_file
    out = tmp_path / f"cli{ext}"
    p = cli("isosurface", *args, "--iso", 10.5, "--scheme", scheme, "--threads", 1, "-o", out,
            "--stats", "json")
    m = tptd.isosurface(np.asfortranarray(a), 10.5, scheme=scheme, spacing=SPACING, threads=1)
    tptd.write(m, tmp_path / f"py{ext}")
    assert (tmp_path / f"py{ext}").read_bytes() == out.read_bytes()
    assert comparable(m.stats) == comparable(cli_stats(p.stdout))
    assert m.triangles.shape == (m.stats["triangles"], 3) and m.triangles.dtype == np.int64
    assert m.tets is None


@pytest.mark.parametrize("scheme, iso", [("tptd", None), ("6fold", None), ("ctd", 10.5)])
def test_decompose_is_the_cli_mesh(cli, raw_file, tmp_path, scheme, iso):
    a, args = raw_file
    out = tmp_path / "cli.vtu"
    iso_args = [] if iso is None else ["--iso", iso]
    p = cli("decompose", *args, "--scheme", scheme, *iso_args, "--threads", 1, "-o", out,
            "--stats", "json")
    m = tptd.decompose(a[:, ::-1, :][:, ::-1, :], scheme=scheme, iso=iso, spacing=SPACING,
                       threads=1)
    tptd.write(m, tmp_path / "py.vtu")
    assert (tmp_path / "py.vtu").read_bytes() == out.read_bytes()
    assert comparable(m.stats) == comparable(cli_stats(p.stdout))


@pytest.mark.parametrize("ext", list(VOLUME_WRITERS))
def test_read_volume_gives_the_cli_mesh_of_every_format(cli, tmp_path, ext):
    a = sample_volume()
    path = tmp_path / f"v{ext}"
    VOLUME_WRITERS[ext](path, a)
    b, spacing, origin = tptd.read_volume(path)
    assert b.shape == a.shape and b.dtype == np.float64 and b.flags.c_contiguous
    assert np.array_equal(b, a)
    assert spacing == SPACING and origin == pytest.approx(ORIGIN, abs=0)
    out = tmp_path / "cli.vtu"
    cli("intervol", path, "--alpha", ALPHA, "--beta", BETA, "-o", out, "--stats", "none")
    m = tptd.interval_volume(b, ALPHA, BETA, spacing=spacing, origin=origin)
    tptd.write(m, tmp_path / "py.vtu")
    assert (tmp_path / "py.vtu").read_bytes() == out.read_bytes()


def test_read_volume_raw_options_are_the_cli_flags(raw_file, tmp_path):
    a, _ = raw_file
    nz, ny, nx = a.shape
    b, spacing, origin = tptd.read_volume(tmp_path / "v.raw", dims=(nx, ny, nz), type="int16",
                                          spacing=SPACING, origin=ORIGIN)
    assert np.array_equal(b, a) and spacing == SPACING and origin == ORIGIN
    # Big endian with a header, the type given as a numpy dtype.
    path = tmp_path / "be.raw"
    path.write_bytes(b"HEADER" + a.astype(">u2" if a.min() >= 0 else ">i2").tobytes())
    c, _, _ = tptd.read_volume(path, dims=(nx, ny, nz), type=np.int16, big_endian=True,
                               header_bytes=6)
    assert np.array_equal(c, a)
