"""The whole-volume check: the exact Betti numbers of an interval volume's mesh against those of
the trilinear field (verify/'s global topology), through the module."""
import numpy as np
import pytest

import tptd

RNG_VOLUME = np.random.default_rng(5).random((8, 9, 10))  # rich in saddles


@pytest.mark.parametrize("scheme", ["tptd", "ctd"])
def test_the_interval_volume_has_the_trilinear_topology(scheme):
    exact = tptd.global_interval_topology(RNG_VOLUME, 0.3, 0.6)
    assert exact["status"] == "certified"
    assert exact["at_alpha"]["status"] == exact["at_beta"]["status"] == "certified"
    mesh = tptd.mesh_topology(tptd.interval_volume(RNG_VOLUME, 0.3, 0.6, scheme=scheme))
    assert mesh["betti_claimed"], mesh["why_not"]
    assert mesh["betti"] == exact["interval"]
    assert exact["interval"][1] > 10  # a volume with many tunnels: the check has teeth


@pytest.mark.parametrize("scheme", ["6fold", "5fold"])
def test_the_check_catches_schemes_that_do_not_preserve_topology(scheme):
    exact = tptd.global_interval_topology(RNG_VOLUME, 0.3, 0.6)
    mesh = tptd.mesh_topology(tptd.interval_volume(RNG_VOLUME, 0.3, 0.6, scheme=scheme))
    assert mesh["betti_claimed"] and mesh["betti"] != exact["interval"]


def test_isosurface_topology_of_one_cell():
    cell = np.array([1, -1.1, -1.2, -1.3, -1.4, -1.5, -1.6, 1.05]).reshape(2, 2, 2)
    exact = tptd.global_topology(cell, 0.0)
    assert exact["status"] == "certified" and exact["surface"] == [2, 0, 0]
    assert tptd.mesh_topology(tptd.isosurface(cell, 0.0))["betti"] == [2, 0, 0]
    assert tptd.mesh_topology(tptd.isosurface(cell, 0.0, scheme="6fold"))["betti"] == [1, 1, 0]


def test_a_critical_isovalue_names_its_sample_in_both_index_orders():
    a = np.arange(24, dtype=np.float64).reshape(2, 3, 4) * 0.5
    t = tptd.global_topology(a, 3.5)  # the sample a[0, 1, 3] (x = 3, y = 1, z = 0)
    assert t["status"] == "critical"
    assert t["witness"]["kind"] == "sample"
    assert t["witness"]["array_index"] == (0, 1, 3) and t["witness"]["where"] == (3, 1, 0)
    assert a[t["witness"]["array_index"]] == 3.5
    up = tptd.global_topology(a, 3.5, nudge="up")
    assert up["status"] == "certified" and up["nudged"] and up["requested"] == "7/2"
    assert up["isovalue"] == t["regular_above"]


def test_rationals_and_bad_input():
    a = RNG_VOLUME[:3, :3, :3]
    assert tptd.global_topology(a, "301/600")["isovalue"] == "301/600"
    assert tptd.global_topology(a, "0.5")["isovalue"] == "1/2"
    assert tptd.global_topology(a, 0.1)["isovalue"] != "1/10"  # the double 0.1 exactly
    for bad in (lambda: tptd.global_topology(a, "x/2"),
                lambda: tptd.global_topology(a, float("nan")),
                lambda: tptd.global_topology(a[0], 0.5),
                lambda: tptd.global_topology(a[:1], 0.5),
                lambda: tptd.global_interval_topology(a, 0.6, 0.3),
                lambda: tptd.global_topology(a, 0.5, nudge="sideways")):
        with pytest.raises(ValueError):
            bad()
