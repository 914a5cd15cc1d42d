"""The README's lateral-force figure (docs/img/lateral-force.svg, `tyre plot lateral-force`)
drawn with matplotlib from the Python package: F2 and M3 against the slip angle at 100, 300 and
1000 N on the built-in passenger tyre, with the stretched string dashed.

Run: python examples/python/lateral_force.py [OUT.png|OUT.svg]   (default lateral-force.png)
"""

import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import tyre  # noqa: E402
import tyre.plot  # noqa: E402


def main(out):
    t = tyre.Tyre.preset("passenger")
    axes = tyre.plot.lateral_force(t, loads=(100, 300, 1000), slip_range_deg=(-5, 5, 0.25))
    fig = axes[0].figure
    fig.tight_layout()
    fig.savefig(out)
    plt.close(fig)
    # The curves' slopes at ε = 0, N/rad: the model's cornering stiffness at each load.
    for row in zip(*(t.characteristics([100, 300, 1000])[k] for k in ("load_n", "cornering_stiffness_n_per_rad"))):
        print(f"P = {row[0]:6.0f} N: C_Fα = {row[1]:8.1f} N/rad")
    print(f"wrote {out}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "lateral-force.png")
