"""A parameter study: cornering stiffness C_Fα against inflation pressure and load.

The built-in passenger tyre's geometry and masses at gauge pressures 1.6 to 3.0 bar, each at
loads 1000 to 4000 N, up to the nominal load (straight rolling, F1 = 0; the finite-deformation
theory, the default, D6). The
characteristics of a tyre come from its geometry and pressure alone, so each pressure is a new
`tyre.Tyre` built from keywords. Writes a table (CSV) and a figure.

Run: python examples/python/cornering_stiffness_study.py [OUT_DIR]   (default .)
"""

import os
import sys

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import tyre  # noqa: E402

PRESSURES_BAR = np.linspace(1.6, 3.0, 8)
LOADS_N = np.array([1000.0, 1500.0, 2000.0, 3000.0, 4000.0])


def passenger_at(pressure_pa):
    """The passenger preset's geometry and masses at gauge pressure ``pressure_pa`` (Pa)."""
    base = tyre.Tyre.preset("passenger").to_dict()["tyre"]
    g, m = base["geometry"], base["mass"]
    return tyre.Tyre(
        a=g["a_m"], b=g["b_m"], psi0_deg=g["psi0_deg"], pressure=pressure_pa,
        tread_density=m["tread_density_kg_per_m"], wheel_mass=m["wheel_mass_kg"],
        inertia_axle=m["inertia_axle_kg_m2"], inertia_vertical=m["inertia_vertical_kg_m2"],
        name=f"passenger at {pressure_pa / 1e5:.2f} bar",
    )


def study():
    """C_Fα (N/rad), shape (pressures, loads)."""
    table = np.empty((len(PRESSURES_BAR), len(LOADS_N)))
    for i, bar in enumerate(PRESSURES_BAR):
        rows = passenger_at(bar * 1e5).characteristics(list(LOADS_N))
        if any(e is not None for e in rows["error"]):
            raise SystemExit(f"a load failed at {bar:.2f} bar: {rows['error']}")
        table[i] = rows["cornering_stiffness_n_per_rad"]
    return table


def main(out_dir):
    table = study()
    csv = os.path.join(out_dir, "cornering-stiffness.csv")
    header = "pressure_bar," + ",".join(f"C_Falpha_at_{p:g}N_n_per_rad" for p in LOADS_N)
    np.savetxt(csv, np.column_stack([PRESSURES_BAR, table]), delimiter=",", header=header,
               comments="", fmt="%.6g")
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for j, p in enumerate(LOADS_N):
        ax.plot(PRESSURES_BAR, table[:, j] / 1e3, marker="o", label=f"P = {p:g} N")
    ax.set_xlabel("gauge pressure (bar)")
    ax.set_ylabel("cornering stiffness C_Fα (kN/rad)")
    ax.set_title("passenger tyre: cornering stiffness against pressure and load")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize="small")
    fig.tight_layout()
    png = os.path.join(out_dir, "cornering-stiffness.png")
    fig.savefig(png)
    plt.close(fig)
    for bar, row in zip(PRESSURES_BAR, table):
        print(f"{bar:4.2f} bar: " + "  ".join(f"{c:8.1f}" for c in row))
    print(f"wrote {csv} and {png}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ".")
