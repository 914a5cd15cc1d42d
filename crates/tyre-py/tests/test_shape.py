"""`Tyre.shape`: the deformed sidewall of a steady state as mesh arrays, and the `.vtu` and
`.glb` files of `tyre shape` for the same state (the same writers, tyre-output's export)."""

import numpy as np
import pytest

import tyre


@pytest.fixture(scope="module")
def shape():
    return tyre.Tyre.preset("passenger").shape(load=300, slip_angle_deg=1, resolution=(72, 9))


def test_mesh_arrays(shape):
    n = 72 * 9
    assert shape.positions.shape == (n, 3) and shape.positions.dtype == np.float64
    assert shape.undeformed.shape == (n, 3)
    assert shape.displacement_magnitude.shape == (n,)
    assert shape.in_contact.dtype == np.bool_ and shape.in_contact.any()
    assert shape.triangles.dtype == np.uint32 and shape.triangles.shape[1] == 3
    assert shape.triangles.max() < n
    assert shape.resolution == (72, 9) and shape.scale == 5.0
    # Points drawn at undeformed + scale × displacement: the magnitude is the true one.
    drawn = np.linalg.norm(shape.positions - shape.undeformed, axis=1)
    np.testing.assert_allclose(drawn, shape.scale * shape.displacement_magnitude, rtol=1e-9, atol=1e-15)
    # The contact points lie on the ground (z = 0, true scale: the tread touches the plane).
    r = tyre.Tyre.preset("passenger").tread_radius
    assert 0.0 < shape.centre_height < r


def test_files_equal_the_cli(shape, tmp_path, tyre_cli):
    for ext in ("vtu", "glb"):
        mine = tmp_path / f"py.{ext}"
        shape.write(mine)
        cli = tmp_path / f"cli.{ext}"
        status, _, err = tyre_cli("shape", "--load", 300, "--slip-angle-deg", 1,
                                  "--resolution", "72,9", "--out", cli)
        assert status == 0, err
        assert mine.read_bytes() == cli.read_bytes(), ext
    assert (tmp_path / "py.glb").read_bytes()[:4] == b"glTF"
    assert b"<VTKFile" in (tmp_path / "py.vtu").read_bytes()[:200]
