"""Bad input raises `ValueError` with the library's message, which names the field, the value
and the valid range (each class of input the command line rejects); valid input for which no
steady state exists raises `tyre.SolveError`; nothing crashes the interpreter."""

import math

import numpy as np
import pytest

import tyre


@pytest.fixture(scope="module")
def t():
    return tyre.Tyre.preset("passenger")


@pytest.mark.parametrize(
    "kwargs,message",
    [
        (dict(load=0), "load = 0 N is not valid"),
        (dict(load=-300), "load = -300 N is not valid"),
        (dict(load=math.nan), "load = NaN N is not valid"),
        (dict(load=math.inf), "load = inf N is not valid"),
        (dict(load=300, slip_angle_deg=95), "slip-angle = "),
        (dict(load=300, speed=-1), "speed = -1 m/s is not valid"),
        (dict(load=300, longitudinal_force=math.inf), "longitudinal-force = inf N is not valid"),
        (dict(load=300, path_radius=0.1), "path-radius = 0.1 m is not valid"),
        (dict(load=300, path_radius=50, slip_angle_deg=1), "slip-angle"),
        (dict(load=300, closure="paper", lateral_force=math.nan), "lateral-force = NaN N is not valid"),
        (dict(load=1e5, theory="linear"), "the steady state is outside the model"),
        (dict(load=8000), "outside the finite theory's hypotheses"),
        (dict(load=300, closure="paper"), 'closure="paper" needs the lateral force'),
        (dict(load=300, lateral_force=20), 'only an input with closure="paper"'),
        (dict(load=300, direction="sideways"), 'direction = "sideways" is not valid: one of "forward", "backward"'),
        (dict(load=300, closure="none"), 'closure = "none" is not valid'),
        (dict(load=300, theory="nonlinear"), 'theory = "nonlinear" is not valid: one of "linear", "finite"'),
        (dict(load=300, method="fast"), 'method = "fast" is not valid: one of "exact", "closed-form"'),
        (dict(load=300, theory="finite", method="exact"), 'method = "exact" is not valid with theory="finite"'),
        (dict(load=300, sidewall="cubic"), 'sidewall = "cubic" is not valid: one of "quadratic", "exact-arcs"'),
    ],
)
def test_bad_steady_input_is_a_value_error(t, kwargs, message):
    with pytest.raises(ValueError) as e:
        t.steady(**kwargs)
    assert message in str(e.value)
    assert not isinstance(e.value, tyre.SolveError)


def test_messages_state_the_valid_range(t):
    with pytest.raises(ValueError, match=r"load = -1 N is not valid: .*> 0"):
        t.steady(load=-1)
    with pytest.raises(ValueError, match=r"speed = -1 m/s is not valid: .*≥ 0"):
        t.steady(load=300, speed=-1)


def test_a_tyre_that_cannot_roll_is_a_value_error():
    printed = tyre.Tyre.preset("passenger", reading="printed")
    with pytest.raises(ValueError, match="coefficients do not allow a steady state"):
        printed.steady(load=300)


def test_no_steady_state_is_a_solve_error(t, tyre_cli):
    # At 10 km/s the tread's centrifugal tension leaves no admissible contact.
    with pytest.raises(tyre.SolveError, match="steady state found") as e:
        t.steady(load=300, speed=1e4)
    assert isinstance(e.value, RuntimeError) and not isinstance(e.value, ValueError)
    # The command line: the same message, exit status 1 (not the usage status 2).
    status, _, err = tyre_cli("steady", "--load", 300, "--speed", 1e4)
    assert status == 1 and str(e.value) in err


@pytest.mark.parametrize(
    "kwargs,message",
    [
        (dict(a=-0.2), "`geometry.a` = -0.2 m is not valid"),
        (dict(b=math.nan), "`geometry.b` = NaN m is not valid"),
        (dict(psi0_deg=190), "`geometry.psi0_deg` = 190 degrees is not valid"),
        (dict(pressure=0), "`inflation.pressure` = 0 Pa is not valid"),
        (dict(wheel_mass=-1), "`mass.wheel_mass` = -1 kg is not valid"),
        (dict(coefficients=dict(n0=-1.0, n1=1.0, n2=1.0, n3=1.0, n12=-100.0)), "override is unstable"),
        (dict(coefficients=dict(n0=-1.0)), 'missing key "n1"'),
        (dict(reading="other"), 'reading = "other" is not valid'),
    ],
)
def test_bad_tyre_values_are_a_value_error(kwargs, message):
    values = dict(a=0.2285, b=0.085, psi0_deg=116.6, pressure=2.2e5, tread_density=2.0,
                  wheel_mass=20.0, inertia_axle=0.9, inertia_vertical=0.5)
    values.update(kwargs)
    with pytest.raises(ValueError) as e:
        tyre.Tyre(**values)
    assert message in str(e.value)
    if "`" in message:  # the library's check of the values, without a line of a generated file
        assert str(e.value).startswith("tyre.Tyre(): `"), str(e.value)


def test_bad_tyre_files_and_presets(tmp_path):
    with pytest.raises(ValueError, match="unknown preset|passenger, truck, bicycle"):
        tyre.Tyre.preset("tractor")
    with pytest.raises(ValueError, match="cannot read|No such file"):
        tyre.Tyre.from_file(tmp_path / "missing.toml")
    f = tmp_path / "bad.toml"
    f.write_text("[geometry]\na = 0.2\nb = 0.08\npsi0_deg = 110\n[inflation]\npressure = 2e5\n")
    with pytest.raises(ValueError, match="mass"):
        tyre.Tyre.from_file(f)


def test_bad_characteristics_loads(t):
    with pytest.raises(ValueError, match=r"loads entry 1 = -3 N, entry 2 = NaN N is not valid"):
        t.characteristics([100, -3, math.nan])
    with pytest.raises(ValueError, match="at least one load"):
        t.characteristics([])


def test_bad_shape_inputs(t, tmp_path):
    with pytest.raises(ValueError, match="scale = -1 is not valid"):
        t.shape(load=300, scale=-1)
    with pytest.raises(ValueError, match="n_psi"):
        t.shape(load=300, resolution=(36, 4))
    s = t.shape(load=300, resolution=(36, 5))
    with pytest.raises(ValueError, match=r"\.vtu.*\.glb|\.glb"):
        s.write(tmp_path / "shape.obj")
    with pytest.raises(ValueError, match="folder"):
        s.write(tmp_path)


def test_bad_scenarios_and_options(t, tmp_path):
    with pytest.raises(ValueError, match="constant"):
        t.simulate("no-such-scenario")
    with pytest.raises(ValueError, match="nodes = 3 is not valid"):
        t.simulate("constant", nodes=3)
    with pytest.raises(ValueError, match="duration = -1 s is not valid"):
        t.simulate("constant", duration=-1)
    with pytest.raises(ValueError, match=r"^scenario dict: .*rig\.lod|lod"):
        t.simulate({"mode": "rig", "duration": 0.01, "rig": {"speed": 2.0, "lod": 300.0}})
    with pytest.raises(ValueError, match="scenario key `rig.load`"):
        t.simulate({"mode": "rig", "duration": 0.01, "rig": {"speed": 2.0, "load": object()}})
    f = tmp_path / "s.toml"
    f.write_text("duration = 'long'\n")
    with pytest.raises(ValueError, match="duration"):
        t.simulate(f)


def test_non_numbers_are_type_errors_not_crashes(t):
    with pytest.raises(TypeError):
        t.steady(load="heavy")
    with pytest.raises((TypeError, ValueError)):
        t.sweep(load=np.array(["a", "b"]))
