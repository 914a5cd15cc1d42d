"""`Tyre.simulate`: a scenario by built-in name, file or dict gives the run of
`tyre simulate` (its JSON summary equal to the CLI's), the time histories as NumPy arrays, a
tqdm bar when asked, and Ctrl-C stops a long run promptly with `KeyboardInterrupt`."""

import _thread
import threading
import time

import numpy as np
import pytest

import tyre
from conftest import REPO, assert_same

#: A short run of the built-in `constant` scenario (300 N, 1°, 20 m/s): 105 steps.
SHORT = dict(nodes=64, duration=0.02)

#: The keys of crates/tyre/scenarios/constant.toml.
CONSTANT = {
    "name": "constant",
    "description": "constant state: 300 N, slip angle 1°, 20 m/s, 0.3 s",
    "mode": "rig",
    "duration": 0.3,
    "rig": {"speed": 20.0, "slip_angle_deg": 1.0, "load": 300.0},
}


@pytest.fixture(scope="module")
def t():
    return tyre.Tyre.preset("passenger")


def test_builtin_run_equals_the_cli(t, cli_json):
    sim = t.simulate("constant", progress=False, **SHORT)
    doc = cli_json("simulate", "--scenario", "constant", "--nodes", 64, "--duration", 0.02, "--json")
    assert_same(sim.to_dict(), doc)
    assert sim.scenario == "constant" and sim.nodes == 64 and sim.dt == doc["dt_s"]


def test_histories_are_arrays(t):
    sim = t.simulate("constant", progress=False, **SHORT)
    (run,) = sim.runs
    n = sim.to_dict()["runs"][0]["samples"]
    assert run["label"] == "constant" and run["drive_frequency_hz"] is None
    for key in ("time_s", "x1_m", "f2_N", "m3_Nm", "p_N", "alpha1_rad", "contact_length_m"):
        assert run[key].shape == (n,) and run[key].dtype == np.float64, key
    assert run["stuck_nodes"].dtype == np.uint64
    assert run["time_s"][0] == 0.0 and run["time_s"][-1] == pytest.approx(0.02, rel=1e-9)
    # Started in its own steady state: the load stays at the commanded 300 N (to the ripple of
    # the node passages, well under a percent at N = 64 over 0.4 m of travel).
    assert np.abs(run["p_N"] / 300.0 - 1.0).max() < 0.02
    assert (np.diff(run["x1_m"]) > 0).all()


def test_a_dict_and_a_file_give_the_builtin_run(t, tmp_path):
    builtin = t.simulate("constant", progress=False, **SHORT).to_dict()
    from_dict = t.simulate(CONSTANT, progress=False, **SHORT).to_dict()
    assert_same(from_dict, builtin)
    path = REPO / "crates" / "tyre" / "scenarios" / "constant.toml"
    assert_same(t.simulate(path, progress=False, **SHORT).to_dict(), builtin)
    assert_same(t.simulate(str(path), progress=False, **SHORT).to_dict(), builtin)
    assert "constant" in tyre.scenarios()


def test_progress_bar_with_tqdm(t, capsys):
    pytest.importorskip("tqdm")
    t.simulate("constant", progress=True, **SHORT)
    assert "simulating `constant`" in capsys.readouterr().err
    t.simulate("constant", progress=False, **SHORT)
    assert capsys.readouterr().err == ""


def test_ctrl_c_stops_a_long_run(t):
    # N = 1024 over the scenario's 0.3 s takes about 12 s on the development machine; a
    # simulated Ctrl-C after 0.5 s must stop it at the next progress report (200 a run).
    timer = threading.Timer(0.5, _thread.interrupt_main)
    start = time.monotonic()
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            t.simulate("constant", nodes=1024, progress=False)
    finally:
        timer.cancel()
    assert time.monotonic() - start < 4.0
