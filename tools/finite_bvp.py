#!/usr/bin/env python3
"""An independent solver of the finite-deformation steady problem (issue 12), by scipy's solve_bvp.

The finite theory is the steady state of the simulator's model (D5) in the continuum limit, with
no linearisation: an exactly inextensible tread (|dR/dphi| = r, the tension its multiplier), the
sidewall potential of (1.13), Pi = n0 u + n1 u^2/2 + n2 v^2/2 + n3 w^2/2 + n12 u' v, with u, v, w
the exact disc-frame components of D5.1, sticking contact, no concentrated vertical reaction at
the edges (2.5), and the lateral closure D3.11 (no kink where the tread enters the contact) or the
paper's (F2 given). Straight rolling at a slip angle and rolling on a circle, forward and
backward. The formulation is written up in docs/finite-bvp-notes.md (labels B1-B10).

Unknowns: on the free arc [alpha2, 2 pi + alpha1], mapped to tau in [0, 1], the tread position
x = rho/r (3) and the tension vector q = T t / (|n0|/r) (3), t the unit tangent; on the circle six
quadratures of the tread's inertial loads besides. Parameters: the edges alpha1, alpha2 and the
contact line's constants (d1, d2, d3 straight; delta, delta1, d2 on the circle).

Run:
  python3 tools/finite_bvp.py            solve every case, run the checks, write tools/finite_reference.json
  python3 tools/finite_bvp.py --check    solve again and compare with the committed file (1e-8 relative)
The linear reference is the CLI, `cargo run -q -p tyre-cli -- steady ... --json` (or --tyre-bin PATH).
Needs numpy and scipy (tools/requirements.txt). Prints PASS/FAIL lines; exits non-zero on a failure.
"""
import argparse
import json
import os
import subprocess
import sys
import time

import numpy as np
from scipy.integrate import solve_bvp

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
REFERENCE = os.path.join(HERE, "finite_reference.json")

# The presets' coefficients, N m, as `tyre coeffs --preset NAME --json` prints them (reading
# "consistent", closed form); r in m, rho in kg/m, m in kg. The Rust test checks that the library
# still gives these.
TYRES = {
    "passenger": dict(n0=-249.0450934801516, n1=19016.018410121054, n2=3686.657858997135,
                      n3=10078.06630391115, n12=671.1238969233301, r=0.3135, rho=2.0, m=20.0),
    "truck": dict(n0=-8200.59052484952, n1=286557.3638862473, n2=45956.537378555084,
                  n3=104371.96463409036, n12=16593.013385285965, r=0.53775, rho=9.0, m=105.0),
}

TOL_FINE = 1e-10       # the reference values (on a mesh split from the tol-1e-9 one, refine())
TOL_COARSE = 1e-9      # the convergence check (values at two tolerances) and --check
TOL_PATH = 1e-6        # the continuation steps
MAX_NODES = 200000
GL_X, GL_W = np.polynomial.legendre.leggauss(48)

FAILS = []


def check(name, ok, detail=""):
    print(("PASS " if ok else "FAIL ") + name + (("  " + detail) if detail else ""))
    if not ok:
        FAILS.append(name)


# ----------------------------------------------------------------------------------------------
# The model
# ----------------------------------------------------------------------------------------------
class Problem:
    """One operating point of one tyre: the ODE (B4), the boundary conditions (B5-B7) and the
    resultants (B8). Lengths in r, forces in N_s = |n0|/r, moments in r N_s."""

    def __init__(self, tyre, P, F1=0.0, eps=0.0, speed=20.0, R=None, direction="forward",
                 closure="leading-edge", F2=None):
        self.tyre = tyre
        self.P, self.F1, self.eps, self.speed, self.R = P, F1, eps, speed, R
        self.direction, self.closure, self.F2_given = direction, closure, F2
        t = TYRES[tyre]
        self.r, self.rho, self.m = t["r"], t["rho"], t["m"]
        self.ns = -t["n0"] / self.r                       # N_s = |n0|/r, N
        self.k0, self.k1, self.k2, self.k3, self.k12 = (t[k] / -t["n0"] for k in ("n0", "n1", "n2", "n3", "n12"))
        self.sign = 1.0 if direction == "forward" else -1.0
        self.circle = R is not None
        self.n_state = 12 if self.circle else 6
        self.md = self.m - 2 * np.pi * self.rho * self.r  # disc mass (D5.2)

    # -- kinematics -----------------------------------------------------------------------------
    def spin(self, p):
        """(Omega, omega, kappa): the spin, the yaw rate and kappa = omega/Omega (B2)."""
        if not self.circle:
            return self.sign * self.speed / self.r, 0.0, 0.0
        omega = self.sign * self.speed / self.R
        kappa = 1.0 / (self.R / self.r + p[3])
        return omega / kappa, omega, kappa

    def contact(self, al, p):
        """Contact position x_c = rho_c/r and tangent t_c = x_c' at alpha (B3)."""
        al = np.asarray(al, dtype=float)
        z = -(1.0 - (p[4] if self.circle else p[3])) * np.ones_like(al)
        if not self.circle:
            ce, se = np.cos(self.eps), np.sin(self.eps)
            x = np.array([-al * ce - p[2], -al * se + p[4], z])
            tc = np.array([-ce * np.ones_like(al), -se * np.ones_like(al), 0 * al])
            return x, tc
        _, _, kappa = self.spin(p)
        phi = kappa * al + p[2]
        x = np.array([-np.sin(phi) / kappa, -p[3] + 2 * np.sin(phi / 2) ** 2 / kappa, z])
        tc = np.array([-np.cos(phi), np.sin(phi), 0 * al])
        return x, tc

    # -- the sidewall ---------------------------------------------------------------------------
    def fields(self, al, x, t):
        """U, V, W, U', V' of the position x and tangent t at alpha (D5.1, exact) (B1)."""
        s, c = np.sin(al), np.cos(al)
        xe1 = -x[0] * s - x[2] * c
        xe3 = x[0] * c - x[2] * s
        te1 = -t[0] * s - t[2] * c
        te3 = t[0] * c - t[2] * s
        return xe1 - 1.0, -xe3, x[1], te1 - xe3, -(te3 + xe1)

    def sidewall(self, al, x, t):
        """Sidewall force on the tread per radian, in N_s (B1):
        f = -[(n0 + n1 U - n12 V') eta1 - (n2 V + n12 U') eta3 + n3 W eta2] / r."""
        U, V, W, Up, Vp = self.fields(al, x, t)
        a = self.k0 + self.k1 * U - self.k12 * Vp
        b = self.k2 * V + self.k12 * Up
        s, c = np.sin(al), np.cos(al)
        # eta1 = (-s, 0, -c), eta3 = (c, 0, -s)
        return -np.array([-a * s - b * c, self.k3 * W, -a * c + b * s])

    def inertial(self, x, t, p):
        """The tread's Coriolis and centrifugal loads in the yawing frame, per radian, in N_s (B4):
        k = -2 rho r^2 omega Omega e3 x t + rho r^2 omega^2 (x1, x2 - R/r, 0)."""
        Om, om, _ = self.spin(p)
        a = self.rho * self.r ** 2 / self.ns
        return np.array([2 * a * om * Om * t[1] + a * om ** 2 * x[0],
                         -2 * a * om * Om * t[0] + a * om ** 2 * (x[1] - self.R / self.r),
                         0 * x[2]])

    def mc(self, p):
        """rho r^2 Omega^2 in N_s: the momentum flux of the moving tread (rho c^2 straight)."""
        Om, _, _ = self.spin(p)
        return self.rho * self.r ** 2 * Om ** 2 / self.ns

    # -- the free arc ---------------------------------------------------------------------------
    def arc(self, p):
        return p[1], 2 * np.pi + p[0]

    def rhs(self, tau, y, p):
        """(B4): x' = t, (T t)' - m_c t' + f + k = 0 with t = q/|q|, solved for q'."""
        a, b = self.arc(p)
        L = b - a
        al = a + tau * L
        x, q = y[0:3], y[3:6]
        T = np.sqrt(np.sum(q * q, axis=0))
        t = q / T
        F = self.sidewall(al, x, t)
        k = None
        if self.circle:
            k = self.inertial(x, t, p)
            F = F + k
        Ft = np.sum(F * t, axis=0)
        Fn = F - Ft * t
        dq = -Ft * t - T * Fn / (T - self.mc(p))
        out = [t, dq]
        if self.circle:
            out += [k, np.cross(x, k, axis=0)]
        return L * np.vstack(out)

    # -- resultants -----------------------------------------------------------------------------
    def contact_integrals(self, p):
        """Integral of the sidewall force and its moment over the contact (Gauss-Legendre)."""
        a1, a2 = p[0], p[1]
        al = 0.5 * (a2 - a1) * GL_X + 0.5 * (a1 + a2)
        w = 0.5 * (a2 - a1) * GL_W
        x, tc = self.contact(al, p)
        f = self.sidewall(al, x, tc)
        return f @ w, np.cross(x, f, axis=0) @ w

    def edge_route(self, ya, yb, p):
        """(B8) Applied force and moment on the disc, from the edge values: the integral of the
        free arc's equation, plus the contact integral. Returns (F in N, M in N m)."""
        fc, mcn = self.contact_integrals(p)
        m = self.mc(p)
        ta, tb = ya[3:6] / np.linalg.norm(ya[3:6]), yb[3:6] / np.linalg.norm(yb[3:6])
        ff = -(yb[3:6] - ya[3:6]) + m * (tb - ta)
        mf = -(np.cross(yb[0:3], yb[3:6]) - np.cross(ya[0:3], ya[3:6])) + m * (
            np.cross(yb[0:3], tb) - np.cross(ya[0:3], ta))
        if self.circle:
            ff = ff - (yb[6:9] - ya[6:9])
            mf = mf - (yb[9:12] - ya[9:12])
        F = self.ns * (fc + ff)
        M = self.ns * self.r * (mcn + mf)
        if self.circle:
            _, om, _ = self.spin(p)
            F = F + np.array([0.0, self.md * self.R * om ** 2, 0.0])
        return F, M

    def bc(self, ya, yb, p):
        a1, a2 = p[0], p[1]
        xc, tc = self.contact(np.array([a1, a2]), p)
        res = [ya[0:3] - xc[:, 1], yb[0:3] - xc[:, 0], [ya[5], yb[5]]]
        F, _ = self.edge_route(ya, yb, p)
        if self.closure == "paper":
            res.append([(F[1] - self.F2_given) / self.ns])
        else:
            # (B7): the free tangent equals the contact tangent at the leading edge.
            yl, k = (yb, 0) if self.direction == "forward" else (ya, 1)
            ql = yl[3:6] / np.linalg.norm(yl[3:6])
            res.append([ql[0] * tc[1, k] - ql[1] * tc[0, k]])
        res.append([(F[0] - self.F1) / self.ns, (F[2] + self.P) / self.ns])
        if self.circle:
            res.append(ya[6:12])
        return np.concatenate([np.atleast_1d(np.asarray(v, dtype=float)) for v in res])

    # -- solving --------------------------------------------------------------------------------
    def solve(self, tau, y, p, tol, max_nodes=MAX_NODES):
        sol = solve_bvp(self.rhs, self.bc, tau, y, p=p, tol=tol, bc_tol=tol, max_nodes=max_nodes)
        if sol.status != 0:
            raise RuntimeError(f"solve_bvp: {sol.message} (P = {self.P} N, tol = {tol})")
        return sol

    def outputs(self, sol):
        p = sol.p
        ya, yb = sol.y[:, 0], sol.y[:, -1]
        F, M = self.edge_route(ya, yb, p)
        out = dict(alpha1=p[0], alpha2=p[1])
        if self.circle:
            _, _, kappa = self.spin(p)
            out.update(d1=np.sin(p[2]) / kappa, d2=p[4], d3=-p[3], delta=p[2], delta1=p[3],
                       spin_ratio=1.0 / kappa)
        else:
            out.update(d1=p[2], d2=p[3], d3=p[4])
        out.update(F1=F[0], F2=F[1], P=-F[2], M2=M[1], M3=M[2])
        return {k: float(v) for k, v in out.items()}

    def ring_route(self, sol):
        """(B8) The same resultants as the sum of the sidewall forces on the whole ring,
        Gauss-Legendre on every mesh interval of the solution's interpolant."""
        a, b = self.arc(sol.p)
        fc, mcn = self.contact_integrals(sol.p)
        tm = sol.x
        gx, gw = np.polynomial.legendre.leggauss(6)
        tau = (0.5 * np.diff(tm)[:, None] * gx[None, :] + 0.5 * (tm[1:] + tm[:-1])[:, None]).ravel()
        w = (0.5 * np.diff(tm)[:, None] * gw[None, :]).ravel() * (b - a)
        y = sol.sol(tau)
        al = a + tau * (b - a)
        t = y[3:6] / np.linalg.norm(y[3:6], axis=0)
        f = self.sidewall(al, y[0:3], t)
        F = self.ns * (fc + f @ w)
        M = self.ns * self.r * (mcn + np.cross(y[0:3], f, axis=0) @ w)
        if self.circle:
            _, om, _ = self.spin(sol.p)
            F = F + np.array([0.0, self.md * self.R * om ** 2, 0.0])
        return F, M

    def kink_loss(self, sol):
        """(B9) r T_e (1 - cos kappa_k) at each edge, N m: T_e = T - rho r^2 Omega^2 the free
        tread's effective tension there and kappa_k the angle between the free and the contact
        tangents (no kink at the leading edge under D3.11)."""
        _, tc = self.contact(np.array([sol.p[0], sol.p[1]]), sol.p)
        out = []
        for end, k in ((-1, 0), (0, 1)):
            q = sol.y[3:6, end]
            T = np.linalg.norm(q)
            out.append(self.r * self.ns * (T - self.mc(sol.p)) * (1.0 - np.dot(q / T, tc[:, k])))
        return out

    def diagnostics(self, sol):
        """Limits of the hypotheses: the contact pressure (vertical ground reaction), the tension T
        and the effective tension T - rho r^2 Omega^2 of the free arc (B4 is singular where it
        vanishes), and how far the free arc dips below the plane (0 when it stays above it)."""
        p = sol.p
        al = np.linspace(p[0], p[1], 201)
        x, tc = self.contact(al, p)
        g3 = -self.sidewall(al, x, tc)[2] * self.ns     # vertical ground reaction, N/rad
        tau = np.linspace(0, 1, 2001)
        y = sol.sol(tau)
        T = np.linalg.norm(y[3:6], axis=0) * self.ns
        height = (y[2] - sol.y[2, 0]) * self.r
        return dict(min_contact_pressure_n_per_rad=float(g3.min()), min_tension_n=float(T.min()),
                    min_effective_tension_n=float(T.min() - self.mc(p) * self.ns),
                    free_arc_below_plane_m=float(max(0.0, -height.min())))


def initial_guess(pb, P):
    """The inflated ring with a small flat contact of the first-order length -P r/n0 (D3.23)."""
    ell = 0.5 * P / pb.ns
    p = np.array([-ell, ell, 0.0, 0.1 * ell, 0.0]) if not pb.circle else None
    tau = np.linspace(0, 1, 201)
    al = ell + tau * (2 * np.pi - 2 * ell)
    x = np.array([-np.sin(al), 0 * al, -np.cos(al)])
    T = 1.0 + pb.mc(p)
    q = T * np.array([-np.cos(al), 0 * al, np.sin(al)])
    return tau, np.vstack([x, q]), p


# ----------------------------------------------------------------------------------------------
# Continuation
# ----------------------------------------------------------------------------------------------
def continue_to(make, start, path, tol=TOL_PATH):
    """Solve make(s) for s along `path`, each from the previous solution (tau, y, p)."""
    tau, y, p = start
    sol = None
    for s in path:
        pb = make(s)
        sol = pb.solve(tau, y, p, tol)
        tau, y, p = sol.x, sol.y, sol.p
    return pb, sol


def respeed(sol, pb_from, pb_to):
    """A solution's (tau, y, p) with the tension raised by the change of rho c^2 between two
    straight problems: the start for a new speed (B4: only T - rho c^2 enters the shape)."""
    y = sol.y.copy()
    T = np.linalg.norm(y[3:6], axis=0)
    y[3:6] *= (T + pb_to.mc(sol.p) - pb_from.mc(sol.p)) / T
    return sol.x, y, sol.p


def load_path(P0, P1, factor=1.6):
    n = max(1, int(np.ceil(np.log(P1 / P0) / np.log(factor))))
    return list(np.geomspace(P0, P1, n + 1)[1:])


def straight_from(pb0, sol, steps=4, **target):
    """Continue a straight solution of pb0 to new inputs P, F1, eps (`target`) in linear steps."""
    base = dict(P=pb0.P, F1=pb0.F1, eps=pb0.eps)

    def make(s):
        d = {k: v + s * (target.get(k, v) - v) for k, v in base.items()}
        return Problem(pb0.tyre, speed=pb0.speed, direction=pb0.direction, closure=pb0.closure,
                       F2=pb0.F2_given, **d)
    return continue_to(make, (sol.x, sol.y, sol.p), np.linspace(0, 1, steps + 1)[1:])


def to_circle(pb0, sol, R, speed):
    """From a straight solution at eps = 0 to the circle of radius R: steps in 1/R (B10)."""
    p = sol.p
    inv = np.geomspace(1e-5, 1.0 / R, 7)
    y = np.vstack([sol.y, np.zeros((6, sol.y.shape[1]))])
    kap = pb0.r * inv[0]
    start = (sol.x, y, np.array([p[0], p[1], kap * p[2], -p[4], p[3]]))
    return continue_to(lambda s: Problem(pb0.tyre, P=pb0.P, F1=pb0.F1, eps=0.0, speed=speed, R=1.0 / s,
                                         direction=pb0.direction, closure=pb0.closure, F2=pb0.F2_given),
                       start, inv)


def refine(pb, sol, full=True):
    """The solve at TOL_COARSE (adaptive mesh) and, when `full`, the reference solve at TOL_FINE.
    Left to refine its own mesh from 1e-9 to 1e-10, solve_bvp adds nodes in one spot of the free
    arc at every pass while the residual there grows (15 passes, to 3e-6, on the 4000 N case). So
    the fine mesh is built here and kept: each interval of the coarse mesh is split into
    ceil((r_i / (TOL_FINE / 4))^(1/4)) equal parts (r_i its residual; fourth-order collocation),
    the collocation equations are solved on it, and the solution is accepted when every interval's
    residual is below 2 TOL_FINE (the file records the largest)."""
    coarse = pb.solve(sol.x, sol.y, sol.p, TOL_COARSE)
    if not full:
        return coarse, None
    x = coarse.x
    parts = np.maximum(2, np.ceil((coarse.rms_residuals / (0.25 * TOL_FINE)) ** 0.25)).astype(int)
    xm = np.concatenate([np.linspace(x[i], x[i + 1], n + 1)[:-1] for i, n in enumerate(parts)] + [x[-1:]])
    fine = solve_bvp(pb.rhs, pb.bc, xm, coarse.sol(xm), p=coarse.p, tol=TOL_FINE, bc_tol=TOL_FINE,
                     max_nodes=xm.size)
    worst = np.max(fine.rms_residuals)
    if fine.x.size != xm.size or worst > 2 * TOL_FINE:
        raise RuntimeError(f"fine solve: residual {worst:.1e} on {fine.x.size} nodes (P = {pb.P} N)")
    return coarse, fine


# ----------------------------------------------------------------------------------------------
# The linear reference (the CLI)
# ----------------------------------------------------------------------------------------------
def linear_cli(args, tyre, P, eps_deg=0.0, speed=20.0, F1=0.0, R=None, direction="forward"):
    cmd = (args.tyre_bin.split() if args.tyre_bin else ["cargo", "run", "-q", "-p", "tyre-cli", "--"])
    cmd += ["steady", "--preset", tyre, "--load", repr(P), "--slip-angle-deg", repr(eps_deg),
            "--speed", repr(speed), "--longitudinal-force", repr(F1), "--direction", direction,
            "--method", "exact", "--json"]
    if R is not None:
        cmd += ["--path-radius", repr(R)]
    out = subprocess.run(cmd, cwd=REPO, check=True, capture_output=True, text=True).stdout
    return json.loads(out)


# ----------------------------------------------------------------------------------------------
# Cases
# ----------------------------------------------------------------------------------------------
KEYS = ("alpha1", "alpha2", "d1", "d2", "d3", "F1", "F2", "P", "M2", "M3")
CIRCLE_KEYS = ("delta", "delta1", "spin_ratio")
# Absolute floors of every comparison, |a - b| <= rtol max(|a|, |b|) + ATOL: dimensionless, N, N m.
ATOL = dict(alpha1=1e-13, alpha2=1e-13, d1=1e-13, d2=1e-13, d3=1e-13, delta=1e-15, delta1=1e-13,
            spin_ratio=1e-11, F1=1e-8, F2=1e-8, P=1e-8, M2=1e-9, M3=1e-9)


def scaled_diff(k, a, b, rtol):
    """|a - b| in units of the allowed difference rtol max(|a|, |b|) + ATOL[k] (pass: <= 1)."""
    return abs(a - b) / (rtol * max(abs(a), abs(b)) + ATOL[k])


def case_record(name, pb, coarse, fine):
    """The file's record of one case; with `fine` None (--check) the values at TOL_COARSE."""
    best = fine if fine is not None else coarse
    tol = TOL_FINE if fine is not None else TOL_COARSE
    out = pb.outputs(best)
    keys = KEYS + (CIRCLE_KEYS if pb.circle else ())
    t = TYRES[pb.tyre]
    rec = dict(
        name=name,
        inputs=dict(tyre=pb.tyre, n0=t["n0"], n1=t["n1"], n2=t["n2"], n3=t["n3"], n12=t["n12"],
                    r=t["r"], rho=t["rho"], m=t["m"], P=pb.P, F1=pb.F1, eps=pb.eps,
                    eps_deg=float(np.degrees(pb.eps)), speed=pb.speed, R=pb.R,
                    direction=pb.direction, closure=pb.closure, F2=pb.F2_given),
        outputs={k: out[k] for k in keys},
        solver=dict(tol=tol, bc_tol=tol, nodes=int(best.x.size),
                    max_rms_residual=float(np.max(best.rms_residuals)),
                    max_bc_residual=float(np.max(np.abs(pb.bc(best.y[:, 0], best.y[:, -1], best.p))))),
    )
    if fine is not None:
        out_c = pb.outputs(coarse)
        print(f"  {'':10s} {'tol ' + format(TOL_COARSE, '.0e'):>22s} {'tol ' + format(TOL_FINE, '.0e'):>22s}"
              "  |change|/max")
        worst = 0.0
        for k in keys:
            a, b = out_c[k], out[k]
            worst = max(worst, scaled_diff(k, a, b, 1e-8))
            print(f"  {k:10s} {a:22.14e} {b:22.14e}  {abs(a - b) / max(abs(a), abs(b), 1e-300):.1e}")
        rec["solver"].update(convergence_tol=TOL_COARSE, convergence_nodes=int(coarse.x.size),
                             max_change_in_units_of_1e_8=float(worst))
        check(f"{name}: converged (values at tol {TOL_COARSE:.0e} and {TOL_FINE:.0e} within 1e-8 + floor)",
              worst <= 1.0, f"max change {worst:.1e} of the allowed; {coarse.x.size} -> {fine.x.size} nodes")
    else:
        print("  " + ", ".join(f"{k} = {out[k]:.12g}" for k in keys))
    F, M = pb.ring_route(best)
    Fa, Ma = pb.edge_route(best.y[:, 0], best.y[:, -1], best.p)
    dF = np.max(np.abs(F - Fa)) / pb.P
    dM = np.max(np.abs(M - Ma)) / (pb.P * pb.r)
    check(f"{name}: ground (edge) route = ring route, F and M", dF < 1e-9 and dM < 1e-9,
          f"max |dF|/P = {dF:.1e}, max |dM|/(P r) = {dM:.1e}; rms residual {np.max(best.rms_residuals):.1e}")
    if not pb.circle:
        # (B9) the power balance: the ground does no work on the sticking tread; material leaving
        # the contact through a kink loses T_e (1 - cos kappa) per unit length, material entering
        # through one would gain it. In both directions M2 + r(...) = L(alpha2) - L(alpha1).
        o = pb.outputs(best)
        lhs = o["M2"] + pb.r * (o["F1"] * np.cos(pb.eps) + o["F2"] * np.sin(pb.eps))
        l1, l2 = pb.kink_loss(best)
        check(f"{name}: M2 + r(F1 cos eps + F2 sin eps) = r T_e (1 - cos kappa) at alpha2 - the same at alpha1 "
              "(power balance)", abs(lhs - (l2 - l1)) <= 1e-9 * pb.P * pb.r,
              f"{lhs:.12f} vs {l2:.12f} - {l1:.12f} N m")
    diag = pb.diagnostics(best)
    check(f"{name}: positive contact pressure and effective tension, free arc above the plane",
          diag["min_contact_pressure_n_per_rad"] > 0 and diag["min_effective_tension_n"] > 0
          and diag["free_arc_below_plane_m"] < 1e-12)
    rec["diagnostics"] = diag
    print("  diagnostics: " + ", ".join(f"{k} = {v:.6g}" for k, v in diag.items()))
    return rec


def run(args):
    t0 = time.time()
    cases = []
    P_START = 1.0

    def straight(tyre, P, eps, **kw):
        start = initial_guess(Problem(tyre, P=P_START, eps=eps, **kw), P_START)
        return continue_to(lambda s: Problem(tyre, P=s, eps=eps, **kw), start, [P_START] + load_path(P_START, P))

    print("== passenger, straight, eps = 1 deg, 20 m/s: continuation in load from P = 1 N ==")
    eps1 = np.radians(1.0)
    pb, sol = straight("passenger", 300.0, eps1, speed=20.0)
    sol300 = sol
    coarse, fine = refine(pb, sol, args.full)
    rec300 = case_record("passenger-300N-1deg", pb, coarse, fine)
    cases.append(rec300)
    pb4k, sol4k = continue_to(lambda s: Problem("passenger", P=s, eps=eps1, speed=20.0), (sol.x, sol.y, sol.p),
                              load_path(300.0, 4000.0))
    coarse, fine4k = refine(pb4k, sol4k, args.full)
    fine4k = fine4k or coarse
    rec4k = case_record("passenger-4000N-1deg", pb4k, coarse, fine4k)
    cases.append(rec4k)

    print("\n== passenger, P = 4000 N, eps = 2 deg, F1 = 200 N ==")
    pb, sol = straight_from(pb4k, fine4k, eps=np.radians(2.0), F1=200.0)
    cases.append(case_record("passenger-4000N-2deg-F1-200N", pb, *refine(pb, sol, args.full)))

    print("\n== passenger, P = 4000 N, eps = 1 deg, backward ==")
    # backward differs only in the closure (B7): continue from the forward state at eps = 0
    pb0, sol0 = straight_from(pb4k, fine4k, eps=0.0)
    pbb, solb = straight_from(Problem("passenger", P=4000.0, eps=0.0, speed=20.0, direction="backward"),
                              sol0, eps=eps1)
    coarse, fineb = refine(pbb, solb, args.full)
    recb = case_record("passenger-4000N-1deg-backward", pbb, coarse, fineb)
    cases.append(recb)
    ob, of = recb["outputs"], rec4k["outputs"]
    dsym = max(abs(ob["F2"] + of["F2"]) / abs(of["F2"]), abs(ob["M3"] - of["M3"]) / abs(of["M3"]),
               abs(ob["alpha1"] + of["alpha2"]), abs(ob["alpha2"] + of["alpha1"]), abs(ob["d3"] + of["d3"]),
               abs(ob["d2"] - of["d2"]))
    check("backward = mirror of forward (alpha1 <-> -alpha2, F2 -> -F2, M3, d2 kept, d3 -> -d3)", dsym < 1e-8,
          f"max difference {dsym:.1e}")

    print("\n== passenger, P = 4000 N, eps = 1 deg, paper closure with F2 = 200 N ==")
    F2_4k = rec4k["outputs"]["F2"]
    pbp = Problem("passenger", P=4000.0, eps=eps1, speed=20.0, closure="paper", F2=F2_4k)
    solp = pbp.solve(fine4k.x, fine4k.y, fine4k.p, TOL_PATH)
    check("paper closure at the leading-edge F2 gives the leading-edge state",
          abs(solp.p[4] - fine4k.p[4]) < 1e-6 * abs(fine4k.p[4]), f"d3 {solp.p[4]:.10e} vs {fine4k.p[4]:.10e}")
    pbp, solp = continue_to(lambda s: Problem("passenger", P=4000.0, eps=eps1, speed=20.0, closure="paper", F2=s),
                            (solp.x, solp.y, solp.p), [200.0])
    cases.append(case_record("passenger-4000N-1deg-paper-F2-200N", pbp, *refine(pbp, solp, args.full)))

    print("\n== passenger, circle R = 30 m, 10 m/s ==")
    for P, base in ((300.0, sol300), (4000.0, sol4k)):
        pbs = Problem("passenger", P=P, eps=eps1, speed=10.0)
        base = pbs.solve(*respeed(base, Problem("passenger", P=P, eps=eps1, speed=20.0), pbs), TOL_PATH)
        pbs, sols = straight_from(pbs, base, eps=0.0)
        pbc, solc = to_circle(pbs, sols, 30.0, 10.0)
        cases.append(case_record(f"passenger-{P:.0f}N-circle-R30m", pbc, *refine(pbc, solc, args.full)))

    print("\n== truck, P = 25000 N, eps = 1 deg, 20 m/s ==")
    pbt, solt = straight("truck", 25000.0, eps1, speed=20.0)
    cases.append(case_record("truck-25000N-1deg", pbt, *refine(pbt, solt, args.full)))

    # -------------------------------------------------------------------- checks
    print("\n== speed independence of straight rolling (0 and 40 m/s against 20 m/s) ==")
    o20 = pb4k.outputs(pb4k.solve(fine4k.x, fine4k.y, fine4k.p, TOL_COARSE))
    for spd in (0.0, 40.0):
        pbv = Problem("passenger", P=4000.0, eps=eps1, speed=spd)
        ov = pbv.outputs(pbv.solve(*respeed(fine4k, pb4k, pbv), TOL_COARSE))
        dv = max(scaled_diff(k, ov[k], o20[k], 1e-9) for k in KEYS)
        check(f"straight, {spd:.0f} m/s: every output as at 20 m/s to 1e-9 (+ floor)", dv <= 1.0,
              f"max difference {dv:.1e} of the allowed")

    print("\n== P -> 0: finite against the linear exact solver (CLI), difference proportional to P ==")
    limit_checks(args)
    print(f"\n(wall time {time.time() - t0:.1f} s)")
    return cases


def limit_checks(args):
    """Finite against linear as P -> 0: over P = 2, 4, 8 N the relative difference of each output
    must fall by a factor 1.8 to 4.4 per doubling (order 1 to 2 in P; the edges come out at order
    2, d2, F2 and M3 at order 1).

    Two offsets are kept out. At eps = 1 deg the finite theory keeps O(eps^2) in-plane terms (the
    tread's lateral slope in its inextensibility) that the linear free arc drops; they are of the
    size of d2 at a few newtons, so the straight check is at eps = 0 (in-plane) and eps = 0.01 deg
    (lateral; the eps = 1 deg differences are printed). On the circle the finite theory keeps the
    tread's O(omega^2) in-plane inertia, so the circle check is at speed 0 (the static turn)."""
    loads = (2.0, 4.0, 8.0)

    def series(tyre, eps_deg, R=None, speed=20.0, f1_per_load=0.0, direction="forward"):
        rows = []
        start = None
        for P in loads:
            F1 = f1_per_load * P
            pb = Problem(tyre, P=P, F1=F1, eps=np.radians(eps_deg) if R is None else 0.0, speed=speed,
                         direction=direction)
            if start is None:
                start = initial_guess(pb, P)
            sol = pb.solve(*start, TOL_PATH)
            start = (sol.x, sol.y, sol.p)
            if R is not None:
                pb, sol = to_circle(pb, sol, R, speed)
            sol = pb.solve(sol.x, sol.y, sol.p, TOL_COARSE)
            lin = linear_cli(args, tyre, P, eps_deg=eps_deg, speed=speed, F1=F1, R=R, direction=direction)
            rows.append((P, pb.outputs(sol), lin))
        return rows

    def ratio_test(label, rows, keys):
        for k in keys:
            rel = [abs(o[k] - lin[k]) / abs(lin[k]) for _, o, lin in rows]
            r1, r2 = rel[1] / rel[0], rel[2] / rel[1]
            check(f"{label}: {k} relative difference falls like P (or P^2)",
                  all(1.8 <= x <= 4.4 for x in (r1, r2)),
                  "rel diff " + ", ".join(f"{v:.3e}" for v in rel) + f" at P = {loads} N; ratios {r1:.3f}, {r2:.3f}")

    ratio_test("straight, eps = 0", series("passenger", 0.0), ("alpha2", "d2"))
    ratio_test("straight, eps = 0.01 deg", series("passenger", 0.01), ("alpha1", "alpha2", "d2", "d3", "F2", "M3"))
    ratio_test("straight, eps = 0.01 deg, backward", series("passenger", 0.01, direction="backward"),
               ("alpha1", "alpha2", "d3", "F2", "M3"))
    ratio_test("straight, eps = 0, F1 = P/4", series("passenger", 0.0, f1_per_load=0.25),
               ("alpha1", "alpha2", "d1", "d2", "M2"))
    for _, o, lin in series("passenger", 1.0):
        print(f"   eps = 1 deg, P = {o['P']:.0f} N (for comparison): rel diff " +
              ", ".join(f"{k} {abs(o[k] - lin[k]) / abs(lin[k]):.3e}" for k in ("alpha2", "d2", "F2", "M3")))
    ratio_test("circle R = 30 m, speed 0", series("passenger", 0.0, R=30.0, speed=0.0), ("alpha2", "d2", "delta1", "F2"))


def compare(cases, ref):
    """--check: every output within 1e-8 relative (+ ATOL) of the committed file."""
    names = {c["name"]: c for c in ref["cases"]}
    for c in cases:
        r = names.get(c["name"])
        if r is None:
            check(f"--check: case {c['name']} is in the committed file", False)
            continue
        worst = max(scaled_diff(k, v, r["outputs"][k], 1e-8) for k, v in c["outputs"].items())
        same_inputs = c["inputs"] == r["inputs"] and set(c["outputs"]) == set(r["outputs"])
        check(f"--check: {c['name']} equals the committed values to 1e-8 (+ floor)", worst <= 1.0 and same_inputs,
              f"max difference {worst:.1e} of the allowed" + ("" if same_inputs else "; the inputs differ"))
    check("--check: the same cases as the committed file", len(ref["cases"]) == len(cases))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="compare with the committed reference file")
    ap.add_argument("--tyre-bin", help="command of the tyre CLI (default: cargo run -q -p tyre-cli --)")
    args = ap.parse_args()
    args.full = not args.check
    cases = run(args)
    doc = dict(
        description="Finite-deformation steady states (issue 12) by tools/finite_bvp.py (scipy solve_bvp); "
                    "SI units, angles in rad; forces and moments applied to the disc with the paper's signs "
                    "(2.8); formulation in docs/finite-bvp-notes.md",
        sidewall="quadratic", reading="consistent", cases=cases)
    if args.check:
        with open(REFERENCE) as fh:
            compare(cases, json.load(fh))
    else:
        with open(REFERENCE, "w") as fh:
            json.dump(doc, fh, indent=1)
            fh.write("\n")
        print(f"wrote {os.path.relpath(REFERENCE, REPO)}")
    print("\n%d check(s) failed%s" % (len(FAILS), (": " + ", ".join(FAILS)) if FAILS else ""))
    if not FAILS:
        print("all checks passed")
    return 1 if FAILS else 0


if __name__ == "__main__":
    sys.exit(main())
