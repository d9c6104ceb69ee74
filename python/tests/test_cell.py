"""cell() and verify_cell() against `tptd cell --json` and `tptd verify --json`, same cells."""
import json

import numpy as np
import pytest

import tptd

CELLS = [
    [1, -1.1, -1.2, -1.3, -1.4, -1.5, -1.6, 1.05],    # TPTD certified, 6-fold fails
    [10, -1.1, -1.2, -1.3, -1.4, -1.5, -1.6, 10.5],
    [-3, -3, 3, -7, 3, -7, -5, 4],                    # a critical point on the boundary
    [-0.9, 0, 0.9, -0.3, 0.6, -0.4, 0.3, 0.5],        # one 1e-17 inside a face
    [0.25, -1, 1, 0, 0, 1, -1, 0.5],
]


def infinities_as_floats(obj):
    """The CLI's JSON writes the unbounded interval ends as "-inf" / "inf" strings."""
    if isinstance(obj, dict):
        return {k: (float(v) if k in ("lower", "upper") and isinstance(v, str) else
                    infinities_as_floats(v)) for k, v in obj.items()}
    if isinstance(obj, list):
        return [infinities_as_floats(v) for v in obj]
    return obj


@pytest.mark.parametrize("values", CELLS)
@pytest.mark.parametrize("scheme, parity", [("tptd", 0), ("6fold", 0), ("5fold", 0),
                                            ("5fold", 1)])
def test_cell_is_cell_json(cli, values, scheme, parity):
    expected = json.loads(cli("cell", *values, "--scheme", scheme, "--parity", parity,
                              "--json").stdout)
    assert tptd.cell(values, scheme=scheme, parity=parity) == expected


def test_a_2x2x2_array_is_indexed_z_y_x():
    values = np.arange(8.0) ** 1.5 - 4
    cube = values.reshape(2, 2, 2)  # cube[z, y, x] = values[x + 2y + 4z]
    assert cube[1, 0, 1] == values[5]
    assert tptd.cell(cube) == tptd.cell(values)
    assert tptd.cell(np.asfortranarray(cube)) == tptd.cell(values)
    assert tptd.cell(values.astype(np.float32)) == tptd.cell(values.astype(np.float32).tolist())


@pytest.mark.parametrize("values", CELLS)
@pytest.mark.parametrize("scheme", ["tptd", "6fold", "5fold"])
def test_verify_cell_is_verify_json(cli, values, scheme):
    p = cli("verify", *values, "--scheme", scheme, "--json", check=False)
    assert p.returncode in (0, 1), p.stderr
    expected = infinities_as_floats(json.loads(p.stdout))
    d = tptd.verify_cell(values, scheme=scheme)
    assert d == expected
    assert d["certified"] == (p.returncode == 0)


def test_verify_cell_tells_certified_from_failing():
    tptd_cert = tptd.verify_cell(CELLS[0])
    assert tptd_cert["certified"] and tptd_cert["valid"]
    assert all(r["match"] for r in tptd_cert["intervals"])
    six = tptd.verify_cell(CELLS[0], scheme="6fold")
    assert not six["certified"]
    assert any(not r["match"] for r in six["intervals"])
    assert tptd.verify_cell(CELLS[0], exact=True)["filtered"] is False
