"""`Tyre.sweep`: NumPy broadcasting over the inputs, each point the steady state of `steady`,
failed points NaN with their reason in `error`, and sweeps from several Python threads at once
(the GIL is released while Rust solves, so the threads really overlap)."""

import threading

import numpy as np
import pytest

import tyre

OUTPUTS = ["alpha1", "alpha2", "d1", "d2", "d3", "delta", "delta1", "spin_ratio", "F1", "F2",
           "P", "M2", "M3", "contact_length_m", "contact_centre_shift_m", "deflection_m"]


@pytest.fixture(scope="module")
def t():
    return tyre.Tyre.preset("passenger")


def test_broadcast_shapes_and_dtypes(t):
    loads = np.array([100.0, 300.0, 1000.0])[:, None, None]
    slips = np.linspace(-2, 2, 5)[None, :, None]
    speeds = np.array([5.0, 20.0])
    r = t.sweep(load=loads, slip_angle_deg=slips, speed=speeds)
    assert isinstance(r, tyre.SweepResult) and isinstance(r, dict)
    for key in ["load", "slip_angle_deg", "longitudinal_force", "speed", *OUTPUTS]:
        assert r[key].shape == (3, 5, 2), key
        assert r[key].dtype == np.float64, key
    assert r["error"].shape == (3, 5, 2) and r["error"].dtype == object
    np.testing.assert_array_equal(r["load"], np.broadcast_to(loads, (3, 5, 2)))
    assert not r.failed.any() and r.failed.dtype == np.bool_
    # Straight rolling: the circle's keys do not apply.
    assert np.isnan(r["delta"]).all()


def test_scalars_lists_and_integers(t):
    r = t.sweep(load=300, slip_angle_deg=1)
    assert r["F2"].shape == () and r["F2"].dtype == np.float64
    assert float(r["F2"]) == t.steady(load=300, slip_angle_deg=1).F2
    r = t.sweep(load=[100, 200], slip_angle_deg=[[0.5], [1.0], [1.5]])
    assert r["F2"].shape == (3, 2)


def test_each_point_is_the_steady_state(t):
    loads = np.array([50.0, 400.0])
    slips = np.array([-1.0, 0.0, 2.5])
    r = t.sweep(load=loads[:, None], slip_angle_deg=slips, longitudinal_force=20.0,
                direction="backward")
    for i, p in enumerate(loads):
        for j, e in enumerate(slips):
            s = t.steady(load=p, slip_angle_deg=e, longitudinal_force=20.0, direction="backward")
            for key in OUTPUTS:
                got, want = r[key][i, j], getattr(s, key)
                if want is None:
                    assert np.isnan(got), key
                else:
                    assert got == want, key


def test_circle_and_paper_closure(t):
    r = t.sweep(load=300, path_radius=np.array([10.0, -20.0, 50.0]))
    s = t.steady(load=300, path_radius=-20.0)
    assert r["delta"][1] == s.delta and r["spin_ratio"][1] == s.spin_ratio
    r = t.sweep(load=300, closure="paper", lateral_force=np.array([10.0, 40.0]))
    # F2 is the input; the finite theory reports the balance of its state (round-off).
    np.testing.assert_allclose(r["F2"], [10.0, 40.0], rtol=1e-12)
    assert r["lateral_force"].shape == (2,)


def test_failed_points_are_nan_with_the_reason(t):
    # A load that is not > 0, a NaN, a speed the tyre cannot roll at, and two good points.
    r = t.sweep(load=np.array([300.0, -5.0, np.nan, 300.0, 200.0]),
                speed=np.array([10.0, 10.0, 10.0, 1e4, 10.0]))
    failed = r.failed
    np.testing.assert_array_equal(failed, [False, True, True, True, False])
    for key in OUTPUTS:
        assert np.isnan(r[key][failed]).all(), key
        assert np.isfinite(r["F2"][~failed]).all()
    assert r["error"][0] is None and r["error"][4] is None
    assert "load = -5 N is not valid" in r["error"][1]
    assert "load = NaN N is not valid" in r["error"][2]
    assert "steady state found" in r["error"][3]
    # The inputs are echoed, even where the point failed.
    assert r["load"][1] == -5.0


def test_inputs_that_do_not_broadcast_are_a_value_error(t):
    with pytest.raises(ValueError, match="broadcast"):
        t.sweep(load=np.ones(3), slip_angle_deg=np.ones(4))
    with pytest.raises(ValueError, match="method"):
        t.sweep(load=300, method="fast")


def test_to_pandas(t):
    pd = pytest.importorskip("pandas")
    r = t.sweep(load=np.array([100.0, 300.0])[:, None], slip_angle_deg=np.array([0.0, 1.0, 2.0]))
    df = r.to_pandas()
    assert isinstance(df, pd.DataFrame) and len(df) == 6
    assert list(df.columns) == list(r)
    np.testing.assert_array_equal(df["F2"].to_numpy(), r["F2"].ravel())


def test_sweeps_from_several_threads_agree_with_one(t):
    # The finite theory (the default), 105 points per sweep, five sweeps at once.
    slips = np.linspace(-5, 5, 21)
    loads = np.linspace(500, 4000, 5)[:, None]
    expected = t.sweep(load=loads, slip_angle_deg=slips)
    results = [None] * 4
    errors = []

    def work(k):
        try:
            other = tyre.Tyre.preset("passenger") if k % 2 else t
            results[k] = other.sweep(load=loads, slip_angle_deg=slips, progress=False)
        except Exception as e:  # noqa: BLE001 - reported below
            errors.append(e)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(4)]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    assert not errors, errors
    for r in results:
        for key in OUTPUTS:
            np.testing.assert_array_equal(r[key], expected[key])


def test_ctrl_c_stops_a_long_sweep(t):
    import _thread
    import time

    # 10^5 points take several seconds; a simulated Ctrl-C after 0.3 s is answered at the end
    # of the chunk of 1000 points being solved (a few tens of milliseconds).
    timer = threading.Timer(0.3, _thread.interrupt_main)
    start = time.monotonic()
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            t.sweep(load=np.linspace(50, 500, 100), slip_angle_deg=np.linspace(-5, 5, 1000)[:, None],
                    theory="linear", progress=False)
    finally:
        timer.cancel()
    assert time.monotonic() - start < 3.0
