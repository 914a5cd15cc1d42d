"""The examples in examples/python/ run and write their figures and table (matplotlib with the
Agg backend; skipped where matplotlib is not installed)."""

import csv
import subprocess
import sys

import pytest

from conftest import REPO

EXAMPLES = REPO / "examples" / "python"


def run(script, *args):
    p = subprocess.run([sys.executable, str(EXAMPLES / script), *map(str, args)],
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    return p.stdout


def test_lateral_force_figure(tmp_path):
    pytest.importorskip("matplotlib")
    out = tmp_path / "lateral-force.png"
    text = run("lateral_force.py", out)
    assert out.stat().st_size > 10_000
    assert "P =    300 N: C_Fα =   3869.6 N/rad" in text  # the finite theory, the default


def test_cornering_stiffness_study(tmp_path):
    pytest.importorskip("matplotlib")
    run("cornering_stiffness_study.py", tmp_path)
    assert (tmp_path / "cornering-stiffness.png").stat().st_size > 10_000
    with open(tmp_path / "cornering-stiffness.csv") as f:
        rows = list(csv.reader(f))
    assert len(rows) == 1 + 8 and len(rows[0]) == 1 + 5
    values = [[float(x) for x in row[1:]] for row in rows[1:]]
    # The stiffness grows with pressure at each load and with load at each pressure.
    for j in range(5):
        column = [v[j] for v in values]
        assert column == sorted(column), j
    for v in values:
        assert v == sorted(v)


def test_plot_helpers(tmp_path):
    pytest.importorskip("matplotlib")
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    import tyre
    import tyre.plot

    t = tyre.Tyre.preset("passenger")
    axes = tyre.plot.lateral_force(t, loads=(300,), slip_range_deg=(-2, 2, 1))
    assert len(axes[0].lines) == 2 + 1  # the curve, its string and the legend's entry
    axes = tyre.plot.load(t, loads=[100, 300, 1000])
    assert len(axes) == 3
    ax = tyre.plot.tread_shape(t, load=300, slip_angle_deg=1)
    assert len(ax.lines) == 3
    sim = t.simulate("constant", nodes=32, duration=0.01, progress=False)
    axes = tyre.plot.history(sim)
    assert len(axes) == 3 and len(axes[0].lines) == 1
    axes[0].figure.savefig(tmp_path / "history.png")
    ax = tyre.plot.contact_top_view(t, load=300, slip_angle_deg=1)
    assert len(ax.lines) == 4
    sine = {"mode": "rig", "duration": 2.0,
            "rig": {"speed": 2.0, "load": 300.0,
                    "slip_angle_deg": {"amplitude_deg": 1.0, "wavelength_m": [2.0, 1.0]}}}
    sim = t.simulate(sine, nodes=32, progress=False)
    axes = tyre.plot.response(sim)
    assert len(axes[0].lines[0].get_xdata()) == 2
    with pytest.raises(ValueError, match="no sine runs"):
        tyre.plot.response(t.simulate("constant", nodes=32, duration=0.01, progress=False))
    plt.close("all")
