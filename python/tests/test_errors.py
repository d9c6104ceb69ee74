"""Bad input raises TypeError, ValueError or OSError with the CLI's message; never a crash."""
import numpy as np
import pytest

import tptd
from volume_files import sample_volume

GOOD = sample_volume((3, 3, 3)).astype(np.float64)


@pytest.mark.parametrize("a, message", [
    (np.float64(3.0), "a: expected a 3-d array a[z, y, x], got a 0-d array"),
    (np.array(3.0), "a: expected a 3-d array a[z, y, x], got a 0-d array"),
    (np.zeros((3, 3)), "a: expected a 3-d array a[z, y, x], got a 2-d array"),
    (np.zeros((2, 2, 2, 2)), "a: expected a 3-d array a[z, y, x], got a 4-d array"),
    (np.zeros((1, 3, 3)), "a volume needs at least 2 samples per axis"),
    (np.zeros((3, 3, 0)), "a volume needs at least 2 samples per axis"),
])
def test_bad_shapes_raise_value_error(a, message):
    for f in (lambda: tptd.interval_volume(a, 0, 1), lambda: tptd.isosurface(a, 0.5),
              lambda: tptd.decompose(a)):
        with pytest.raises(ValueError) as e:
            f()
        assert str(e.value) == message


def test_nan_and_inf_samples_name_the_flat_index():
    for bad in (np.nan, np.inf):
        a = GOOD.copy()
        a[1, 2, 0] = bad  # flat index 0 + 3 * (2 + 3 * 1) = 15 (x fastest, as the CLI counts)
        with pytest.raises(ValueError, match=r"^volume: sample 15 is NaN or Inf$"):
            tptd.interval_volume(a, 0, 1)


@pytest.mark.parametrize("a", [np.zeros((2, 2, 2), complex), np.array([[["x"] * 2] * 2] * 2),
                               np.zeros((2, 2, 2), object)])
def test_non_numeric_arrays_raise_type_error(a):
    with pytest.raises(TypeError, match=r"^a: expected real numbers, got an array of dtype"):
        tptd.interval_volume(a, 0, 1)


def test_bad_arguments_raise_value_error_with_the_cli_messages(cli):
    cases = [
        (lambda: tptd.interval_volume(GOOD, 2, 1), "alpha 2 is greater than beta 1"),
        (lambda: tptd.interval_volume(GOOD, np.nan, 1), "alpha or beta is NaN"),
        (lambda: tptd.interval_volume(GOOD, 0, 1, scheme="7fold"),
         "scheme: expected tptd, ctd, std, 6fold or 5fold, got '7fold'"),
        (lambda: tptd.isosurface(GOOD, np.inf), "iso: must be finite, got 'inf'"),
        (lambda: tptd.decompose(GOOD, scheme="std"), "scheme std/ctd needs iso"),
        (lambda: tptd.interval_volume(GOOD, 0, 1, spacing=(1, 0, 1)),
         "volume: spacing must be finite and > 0, origin finite"),
        (lambda: tptd.interval_volume(GOOD, 0, 1, spacing=(1, 1)),
         "spacing: expected 3 numbers (x, y, z)"),
        (lambda: tptd.interval_volume(GOOD, 0, 1, threads=-1),
         "threads: expected a non-negative integer"),
    ]
    for f, message in cases:
        with pytest.raises(ValueError) as e:
            f()
        assert str(e.value) == message
    # The same words as the CLI's (which names its options with "--").
    p = cli("intervol", "--synthetic", "sphere", "--alpha", 2, "--beta", 1, check=False)
    assert p.returncode == 2 and "--alpha 2 is greater than --beta 1" in p.stderr
    p = cli("intervol", "--synthetic", "sphere", "--scheme", "7fold", check=False)
    assert "--scheme: expected tptd, ctd, std, 6fold or 5fold, got '7fold'" in p.stderr


def test_file_errors_raise_os_error_with_the_cli_message(cli, tmp_path):
    truncated = tmp_path / "t.nrrd"
    truncated.write_bytes(b"NRRD0004\ntype: short\ndimension: 3\nsizes: 4 4 4\n"
                          b"endian: little\nencoding: raw\n\n" + bytes(10))
    nan = tmp_path / "nan.raw"
    nan.write_bytes(np.array([0, 1, np.nan, 2, 3, 4, 5, 6], "<f4").tobytes())
    cases = [
        (tmp_path / "missing.nii", {}),
        (tmp_path / "wrong.xyz", {}),
        (truncated, {}),
        (nan, {"dims": (2, 2, 2), "type": "float32"}),
        (nan, {"dims": (2, 2, 3), "type": "float32"}),
    ]
    for path, raw in cases:
        with pytest.raises(OSError) as e:
            tptd.read_volume(path, **raw)
        assert str(e.value).startswith(f"{path}: ")
        flags = []
        if raw:
            flags = ["--dims", ",".join(map(str, raw["dims"])), "--type", raw["type"]]
        p = cli("intervol", path, *flags, check=False)
        assert p.returncode == 2
        assert p.stderr == f"tptd intervol: error: {e.value}\n"


def test_bad_raw_options():
    with pytest.raises(ValueError, match=r"^raw input needs dims=\(NX, NY, NZ\)$"):
        tptd.read_volume("v.raw", type="int16")
    with pytest.raises(ValueError, match=r"^type: unknown sample type 'int64'$"):
        tptd.read_volume("v.raw", dims=(2, 2, 2), type="int64")
    with pytest.raises(TypeError, match=r"unexpected keyword argument 'dim'"):
        tptd.read_volume("v.raw", dim=(2, 2, 2))


def test_write_errors(tmp_path):
    m = tptd.interval_volume(GOOD, -10, 10)
    with pytest.raises(ValueError, match=r"\.ply"):
        tptd.write(m, tmp_path / "m.ply")  # a surface format for a tet mesh
    with pytest.raises(OSError, match=r"^" + str(tmp_path / "no" / "m.vtu")):
        tptd.write(m, tmp_path / "no" / "m.vtu")
    assert list(tmp_path.iterdir()) == []


def test_cell_errors_are_the_cli_messages(cli):
    cases = [
        (lambda: tptd.cell([1, 2, 3]), "expected 8 corner values, got 3"),
        (lambda: tptd.cell([1, 2, 3, 4, 5, 6, 7, np.nan]),
         "corner value 7: must be finite, got 'nan'"),
        (lambda: tptd.cell(np.zeros(8), scheme="std"),
         "scheme must be 5fold, 6fold or tptd, got 'std'"),
        (lambda: tptd.cell(np.zeros(8), parity=2), "parity must be 0 or 1, got '2'"),
    ]
    for f, message in cases:
        with pytest.raises(ValueError) as e:
            f()
        assert str(e.value) == message
    assert "expected 8 corner values, got 3" in cli("cell", 1, 2, 3, check=False).stderr
    assert "corner value 7: must be finite, got 'nan'" in cli(
        "cell", 1, 2, 3, 4, 5, 6, 7, "nan", check=False).stderr
    with pytest.raises(TypeError):
        tptd.cell(np.zeros(8, complex))


def test_verify_cell_errors_are_the_cli_messages(cli):
    if not hasattr(tptd, "verify_cell"):
        pytest.fail("tptd built without the oracle (TPTD_BUILD_VERIFY=OFF)")
    with pytest.raises(ValueError) as e:
        tptd.verify_cell([1, 2, 3, 4, 5, 6, 7, np.inf])
    assert str(e.value) == "value 7: must be finite, got 'inf'"
    assert str(e.value) in cli("verify", 1, 2, 3, 4, 5, 6, 7, "inf", check=False).stderr
    with pytest.raises(ValueError) as e:
        tptd.verify_cell(np.zeros(8), scheme="ctd")
    assert str(e.value) == "scheme: expected 5fold, 6fold or tptd, got 'ctd'"
    assert str(e.value) in cli("verify", *[0] * 8, "--scheme", "ctd", check=False).stderr
