"""The pictures of ``tyre plot`` drawn with matplotlib (an optional dependency), so that a figure
can be styled in the user's own notebook. Each function takes an optional ``ax`` (or ``axes``)
to draw into and returns the matplotlib axes it drew on.

Units as in the rest of the package: N, N·m, m (lengths on the plots in mm), slip angles in
degrees on the axes.
"""

import numpy as np

#: Loads of ``lateral_force`` by default, N (those of ``tyre plot lateral-force``).
CURVE_LOADS = (100.0, 300.0, 1000.0)
#: Slip angles of ``lateral_force`` by default, degrees: (start, stop, step), both ends included.
SLIP_RANGE_DEG = (-5.0, 5.0, 0.25)
#: The load axis of ``load`` by default: 40 loads from 10 to 3000 N, log-spaced.
LOAD_AXIS = (10.0, 3000.0, 40)


def _pyplot():
    try:
        import matplotlib.pyplot as plt
    except ImportError:
        raise ImportError("tyre.plot needs matplotlib: pip install matplotlib") from None
    return plt


def _axes(axes, n):
    if axes is not None:
        return list(np.atleast_1d(axes))
    plt = _pyplot()
    _, created = plt.subplots(n, 1, figsize=(7, 2.6 * n + 0.6), sharex=True, squeeze=False)
    return list(created[:, 0])


def _range(start, stop, step):
    count = int(np.floor((stop - start) / step + 1e-9)) + 1
    return start + step * np.arange(count)


def lateral_force(tyre, loads=CURVE_LOADS, slip_range_deg=SLIP_RANGE_DEG, axes=None, **steady):
    """F₂ and M₃ against the slip angle, one curve per load (N), with the stretched string of
    D3.12 dashed (``F₂ = 2c_y(σ + a)²ε``, ``M₃ = −2c_y a(σ² + σa + a²/3)ε`` with the model's own
    contact half-length ``a`` at ε = 0). ``steady`` takes the keywords of ``Tyre.steady``
    (speed, theory, …). Returns the two axes (F₂, M₃)."""
    ax_f, ax_m = _axes(axes, 2)
    eps = _range(*slip_range_deg)
    loads = np.asarray(loads, dtype=float)
    result = tyre.sweep(load=loads[:, None], slip_angle_deg=eps[None, :], **steady)
    for k, load in enumerate(loads):
        half = 0.5 * tyre.steady(load=load, **steady).contact_length_m
        string = tyre.stretched_string(half)
        line = ax_f.plot(eps, result["F2"][k], label=f"P = {load:g} N")[0]
        colour = line.get_color()
        ax_m.plot(eps, result["M3"][k], color=colour, label=f"P = {load:g} N")
        rad = np.radians(eps)
        ax_f.plot(eps, string["cornering_stiffness_n_per_rad"] * rad, "--", color=colour, lw=1)
        ax_m.plot(eps, -string["aligning_stiffness_n_m_per_rad"] * rad, "--", color=colour, lw=1)
    ax_f.plot([], [], "k--", lw=1, label="stretched string (D3.12)")
    ax_f.set_ylabel("F₂ (N)")
    ax_m.set_ylabel("M₃ (N·m)")
    ax_m.set_xlabel("slip angle ε (deg)")
    ax_f.set_title(f"{tyre.name}: lateral force and aligning moment")
    ax_f.legend(fontsize="small")
    for ax in (ax_f, ax_m):
        ax.grid(True, alpha=0.3)
    return [ax_f, ax_m]


def load(tyre, loads=None, axes=None):
    """Contact length (mm), deflection r·d₂ (mm) and vertical stiffness ∂P/∂(r·d₂) (N/mm)
    against load (N, log scale; default 40 loads from 10 to 3000 N), straight rolling at
    ε = 0, loads outside the linear validity shaded. Returns the three axes."""
    if loads is None:
        lo, hi, n = LOAD_AXIS
        loads = np.geomspace(lo, hi, n)
    c = tyre.characteristics(list(np.asarray(loads, dtype=float)))
    axs = _axes(axes, 3)
    p = c["load_n"]
    for ax, key, scale, label in zip(
        axs,
        ("contact_length_m", "deflection_m", "vertical_stiffness_n_per_m"),
        (1e3, 1e3, 1e-3),
        ("contact length (mm)", "deflection r·d₂ (mm)", "vertical stiffness (N/mm)"),
    ):
        ax.plot(p, c[key] * scale, marker=".")
        ax.set_ylabel(label)
        ax.set_xscale("log")
        ax.grid(True, alpha=0.3)
        outside = ~c["within_validity"]
        if outside.any():
            ax.fill_between(
                p, 0, 1, where=outside, transform=ax.get_xaxis_transform(), color="0.85",
                label="outside the linear validity",
            )
    axs[0].set_title(f"{tyre.name}: against load")
    axs[0].legend(fontsize="small")
    axs[-1].set_xlabel("load P (N)")
    return axs


def tread_shape(tyre, load=300.0, slip_angle_deg=1.0, ax=None, **steady):
    """r·U, r·V, r·W (mm) against α (deg) around the whole circumference, the contact arc
    shaded. ``steady`` takes the keywords of ``Tyre.steady``. Returns the axes."""
    if ax is None:
        ax = _axes(None, 1)[0]
    s = tyre.steady(load=load, slip_angle_deg=slip_angle_deg, **steady)
    shape = s.shape
    alpha = np.degrees(shape["alpha"])
    r_mm = tyre.tread_radius * 1e3
    for key, label in (("U", "r·U radial"), ("V", "r·V circumferential"), ("W", "r·W lateral")):
        ax.plot(alpha, r_mm * shape[key], label=label)
    ax.axvspan(np.degrees(s.alpha1), np.degrees(s.alpha2), color="0.85", label="contact")
    ax.set_xlabel("α (deg)")
    ax.set_ylabel("displacement (mm)")
    ax.set_title(f"{tyre.name}: tread shape, P = {load:g} N, ε = {slip_angle_deg:g}°")
    ax.legend(fontsize="small")
    ax.grid(True, alpha=0.3)
    return ax


def history(simulation, quantities=("f2_N", "m3_Nm", "slip_angle_rad"), axes=None):
    """Time histories of a ``tyre.Simulation``, one panel per quantity (the column names of
    ``Simulation.runs``), one line per run. Returns the axes."""
    axs = _axes(axes, len(quantities))
    for run in simulation.runs:
        for ax, q in zip(axs, quantities):
            ax.plot(run["time_s"], run[q], label=run["label"])
    for ax, q in zip(axs, quantities):
        ax.set_ylabel(q)
        ax.grid(True, alpha=0.3)
    axs[0].set_title(f"scenario `{simulation.scenario}`")
    if len(simulation.runs) > 1:
        axs[0].legend(fontsize="small")
    axs[-1].set_xlabel("time_s")
    return axs


def contact_top_view(tyre, load=300.0, slip_angle_deg=1.0, ax=None, **steady):
    """The string picture seen from above: the lower half of the tread (longitudinal
    ``x = −r sin α (1 + U) − r V cos α`` forward, lateral ``y = r W`` along x₂, both in mm), the
    contact line highlighted, the wheel plane and the direction of travel (rotated ε from the
    heading). Matplotlib's axes are not equal: the lateral scale is the data's own. Returns the
    axes."""
    if ax is None:
        ax = _axes(None, 1)[0]
    s = tyre.steady(load=load, slip_angle_deg=slip_angle_deg, **steady)
    shape = s.shape
    alpha = np.asarray(shape["alpha"])
    r_mm = tyre.tread_radius * 1e3
    x = -r_mm * (np.sin(alpha) * (1.0 + shape["U"]) + shape["V"] * np.cos(alpha))
    y = r_mm * shape["W"]
    lower = np.cos(alpha) > 0.0
    ax.plot(x[lower], y[lower], color="0.4", lw=1, label="tread centre line (free)")
    contact = shape["in_contact"]
    ax.plot(x[contact], y[contact], color="C3", lw=2.5, label="contact line")
    ax.axhline(0.0, color="k", lw=0.8, ls=":", label="wheel plane")
    eps = np.radians(slip_angle_deg)
    span = np.array([-r_mm, r_mm])
    ax.plot(span, span * np.tan(eps), color="C0", lw=1, ls="--", label="direction of travel (ε)")
    ax.set_xlabel("x, forward (mm)")
    ax.set_ylabel("y = r·W, along the axle (mm)")
    ax.set_title(f"{tyre.name}: contact seen from above, P = {load:g} N, ε = {slip_angle_deg:g}°")
    ax.legend(fontsize="small")
    ax.grid(True, alpha=0.3)
    return ax


def response(simulation, axes=None):
    """The frequency response of a sine-steer simulation (``Simulation.to_dict()``'s
    ``frequency_response``): the gain of F₂ over the cornering stiffness and the phase (deg)
    against the frequency (Hz). Returns the two axes."""
    points = simulation.to_dict()["frequency_response"]
    if not points:
        raise ValueError(f"scenario `{simulation.scenario}` has no sine runs: no frequency response")
    ax_g, ax_p = _axes(axes, 2)
    f = np.array([p["frequency"] for p in points])
    order = np.argsort(f)
    ax_g.plot(f[order], np.array([p["gain_ratio"] for p in points])[order], marker="o")
    ax_p.plot(f[order], np.array([p["phase_deg"] for p in points])[order], marker="o")
    ax_g.set_ylabel("gain / C_Fα")
    ax_p.set_ylabel("phase (deg)")
    ax_p.set_xlabel("frequency (Hz)")
    ax_g.set_title(f"scenario `{simulation.scenario}`: frequency response of F₂")
    for ax in (ax_g, ax_p):
        ax.set_xscale("log")
        ax.grid(True, alpha=0.3)
    return [ax_g, ax_p]
