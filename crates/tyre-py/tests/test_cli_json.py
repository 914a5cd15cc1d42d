"""The bindings give the command line's numbers: `SteadyState.to_dict()` equals the object of
`tyre steady --json` on the same inputs (to 1e-12), and so do the coefficients, the derived
quantities, the characteristics and the presets. Both sides are the same library; what this
pins is the translation of the keywords (degrees, defaults, closures, theories) and that
`to_dict()` is built by tyre-output's JSON module, so a key the CLI gains appears here too."""

import numpy as np
import pytest

import tyre
from conftest import assert_same

# (keywords of Tyre.steady, flags of `tyre steady`); the linear theory explicitly.
CASES = [
    (dict(load=300, slip_angle_deg=1), ["--load", 300, "--slip-angle-deg", 1]),
    (dict(load=1000, slip_angle_deg=-2.5, speed=25), ["--load", 1000, "--slip-angle-deg", -2.5, "--speed", 25]),
    (dict(load=300, longitudinal_force=80, slip_angle_deg=0.5), ["--load", 300, "--longitudinal-force", 80, "--slip-angle-deg", 0.5]),
    (dict(load=500, path_radius=30.0), ["--load", 500, "--path-radius", 30]),
    (dict(load=500, path_radius=-12.0, speed=8), ["--load", 500, "--path-radius", -12, "--speed", 8]),
    (dict(load=300, slip_angle_deg=1, direction="backward"), ["--load", 300, "--slip-angle-deg", 1, "--direction", "backward"]),
    (dict(load=300, closure="paper", lateral_force=50), ["--load", 300, "--closure", "paper", "--lateral-force", 50]),
    (dict(load=300, slip_angle_deg=1, method="closed-form"), ["--load", 300, "--slip-angle-deg", 1]),
    (dict(load=20, slip_angle_deg=3), ["--load", 20, "--slip-angle-deg", 3]),
]


@pytest.mark.parametrize("kwargs,flags", CASES, ids=[str(c[0]) for c in CASES])
def test_steady_equals_the_cli_json(cli_json, kwargs, flags):
    t = tyre.Tyre.preset("passenger")
    state = t.steady(theory="linear", **kwargs)
    method = kwargs.get("method", "exact")
    doc = cli_json("steady", "--json", "--method", method, *flags)
    assert_same(state.to_dict(), doc)
    # The attributes are the document's top-level keys; the samples are arrays of it.
    for key in ("alpha1", "alpha2", "d1", "d2", "d3", "F1", "F2", "P", "M2", "M3",
                "delta", "delta1", "spin_ratio", "contact_length_m", "deflection_m", "method"):
        assert getattr(state, key) == doc[key], key
    assert state.operating_point == doc["operating_point"]
    assert state.edge_reactions == doc["edge_reactions"]
    assert state.warnings == doc["warnings"]
    shape = state.shape
    assert shape["U"].dtype == np.float64 and shape["in_contact"].dtype == np.bool_
    np.testing.assert_array_equal(shape["W"], doc["shape"]["W"])
    np.testing.assert_array_equal(shape["in_contact"], doc["shape"]["in_contact"])
    tension = np.array([np.nan if x is None else x for x in doc["shape"]["tension_n"]])
    np.testing.assert_array_equal(shape["tension_n"], tension)
    mu3 = [row["mu3_n_per_rad"] for row in doc["contact_reactions"]]
    np.testing.assert_array_equal(state.contact_reactions["mu3_n_per_rad"], mu3)


@pytest.mark.parametrize("preset", ["passenger", "truck", "bicycle"])
def test_another_preset_and_the_printed_reading(cli_json, preset):
    t = tyre.Tyre.preset(preset)
    assert_same(t.steady(load=200, slip_angle_deg=1.5, theory="linear").to_dict(),
                cli_json("steady", "--json", "--theory", "linear", "--preset", preset, "--load", 200,
                         "--slip-angle-deg", 1.5))
    printed = tyre.Tyre.preset(preset, reading="printed")
    assert_same(printed.to_dict(), cli_json("coeffs", "--json", "--preset", preset, "--reading", "printed"))


def test_a_tyre_file_equals_the_cli(cli_json, tmp_path):
    f = tmp_path / "mine.toml"
    f.write_text(
        'name = "mine"\n[geometry]\na = 0.25\nb = 0.09\npsi0_deg = 110\n[inflation]\npressure = 2.5e5\n'
        "[mass]\ntread_density = 2.2\nwheel_mass = 22\ninertia_axle = 1.0\ninertia_vertical = 0.6\n"
    )
    t = tyre.Tyre.from_file(f)
    assert t.name == "mine"
    assert_same(t.to_dict(), cli_json("coeffs", "--json", "--tyre", f))
    assert_same(t.steady(load=400, slip_angle_deg=2).to_dict(),
                cli_json("steady", "--json", "--tyre", f, "--load", 400, "--slip-angle-deg", 2))


def test_keyword_tyre_equals_its_file(cli_json, tmp_path):
    t = tyre.Tyre(a=0.25, b=0.09, psi0_deg=110, pressure=2.5e5, tread_density=2.2,
                  wheel_mass=22, inertia_axle=1.0, inertia_vertical=0.6, name="kw")
    f = tmp_path / "kw.toml"
    f.write_text(
        '[geometry]\na = 0.25\nb = 0.09\npsi0_deg = 110\n[inflation]\npressure = 2.5e5\n'
        "[mass]\ntread_density = 2.2\nwheel_mass = 22\ninertia_axle = 1.0\ninertia_vertical = 0.6\n"
    )
    assert_same(t.coefficients(), cli_json("coeffs", "--json", "--tyre", f)["coefficients"])


def test_coefficients_derived_and_presets(cli_json):
    t = tyre.Tyre.preset("passenger")
    doc = cli_json("coeffs", "--json")
    assert_same(t.to_dict(), doc)
    assert_same(t.coefficients(), doc["coefficients"])
    assert list(t.coefficients()) == ["n0", "n1", "n2", "n3", "n12"]
    assert_same(t.derived(), doc["derived"])
    assert_same(tyre.presets(), cli_json("presets", "--json"))


def test_characteristics_equal_the_cli(cli_json):
    t = tyre.Tyre.preset("passenger")
    loads = [10, 100, 300, 1000]
    c = t.characteristics(loads)
    doc = cli_json("characteristics", "--json", "--loads", ",".join(map(str, loads)))
    assert_same(c.document, doc)
    for k, row in enumerate(doc["rows"]):
        for key, value in row.items():
            if key != "warnings":
                assert c[key][k] == value, key
    assert all(e is None for e in c["error"])
    default = t.characteristics()
    assert_same(default.document, cli_json("characteristics", "--json"))


def test_the_default_load_is_the_nominal_load_as_on_the_cli(cli_json, tmp_path):
    # The finite theory (the default) at the preset's nominal load (4000 N), as `tyre steady`.
    t = tyre.Tyre.preset("passenger")
    state = t.steady(slip_angle_deg=1)
    assert state.P == pytest.approx(4000, rel=1e-12) and state.to_dict()["theory"] == "finite"
    assert_same(state.to_dict(), cli_json("steady", "--json", "--slip-angle-deg", 1))
    # A tyre without a nominal load: the load is required.
    f = tmp_path / "bare.toml"
    f.write_text(
        '[geometry]\na = 0.25\nb = 0.09\npsi0_deg = 110\n[inflation]\npressure = 2.5e5\n'
        "[mass]\ntread_density = 2.2\nwheel_mass = 22\ninertia_axle = 1.0\ninertia_vertical = 0.6\n"
    )
    with pytest.raises(ValueError, match="nominal load"):
        tyre.Tyre.from_file(f).steady()
