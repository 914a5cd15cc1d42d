#!/usr/bin/env python3
"""Numerical and symbolic checks for docs/derivation-steady.md (labels D3.k, D4.k).

Steady rolling of the Vil'ke & Dvornikov (1998) tyre: straight rolling at slip angle eps
(section 3) and, briefly, rolling on a circle (section 4).

What is checked (each block prints PASS/FAIL lines and the numbers quoted in the document):
  S  symbolic (sympy): contact kinematics (3.1)-(3.3), free-arc equations (3.4) from the
     Lagrangian, cancellation of g0, tension nu(alpha), roots (3.5)/E3.1, Vandermonde (3.8),
     circle kinematics (4.2)-(4.7) and the yaw inertia load of the free tread.
  A  the exact linear straight-rolling problem (problem E of D3.10) as an algebraic system:
     in-plane (10 unknowns per edge pair) and lateral (5 unknowns) for given edges, then the
     edges (alpha1, alpha2) from the inputs (P, F1).
  B  the same problem as a two-point BVP of the free-arc ODEs (scipy.integrate.solve_bvp) with
     the same boundary conditions, no exponential ansatz; agreement with A.
  C  resultants by two routes (ground reactions, eqs (2.10); sidewall forces on the ring),
     energy identity M2 = -r(F1 cos eps + F2 sin eps), speed independence.
  D  lateral closure: paper's form (F2 free) vs leading-edge no-kink; closed forms D3.19-D3.21;
     stretched-string limits.
  FO first-order closed forms (3.9)-(3.11) as printed vs corrected vs exact.
  F  section 4: turn-slip side force vs aligning stiffness (reciprocity).

Run:  python3 tools/steady_check.py        (needs numpy, scipy, sympy)
"""
import sys
import numpy as np
import sympy as sp
from scipy.integrate import solve_bvp
from scipy.optimize import fsolve

# ----------------------------------------------------------------------------------------
# default tyre (docs/derivation.md D1.8)
N0, N1, N2, N3, N12 = -249.05, 19016.0, 3686.7, 10078.0, 671.12   # N m
R_T = 0.3135      # m, tread radius r
RHO = 2.0         # kg/m, tread density

FAILS = []


def check(name, ok, detail=""):
    print(("PASS " if ok else "FAIL ") + name + (("  " + detail) if detail else ""))
    if not ok:
        FAILS.append(name)


def roots(n0=N0, n1=N1, n2=N2, n12=N12):
    """D^2 = -nbar +- sqrt(nbar^2 - 1 + n2/n0) (E3.1); returns positive D1 (slow), D3 (fast)."""
    nbar = 1 + (n1 / 2 + n12) / n0
    disc = nbar ** 2 - 1 + n2 / n0
    d2a = -nbar - np.sqrt(disc + 0j)
    d2b = -nbar + np.sqrt(disc + 0j)
    Ds = sorted([np.sqrt(d2a), np.sqrt(d2b)], key=lambda z: abs(z))
    return Ds[0], Ds[1], nbar


D1c, D3c, NBAR = roots()
assert abs(D1c.imag) < 1e-12 and abs(D3c.imag) < 1e-12, "complex roots: basis below assumes real"
D1, D3 = D1c.real, D3c.real
GAM = np.sqrt(-N3 / N0)
SIGMA = R_T / GAM                # relaxation length, m
CY = N3 / R_T ** 3               # lateral foundation stiffness, N/m^2
T0 = -N0 / R_T                   # tread tension at rest, N

GL_X, GL_W = np.polynomial.legendre.leggauss(64)


def quad(f, a, b):
    x = 0.5 * (b - a) * GL_X + 0.5 * (b + a)
    return 0.5 * (b - a) * np.sum(GL_W * f(x))


def quad_long(f, a, b, pieces=64):
    edges = np.linspace(a, b, pieces + 1)
    return sum(quad(f, edges[i], edges[i + 1]) for i in range(pieces))


# ========================================================================================
# S. symbolic checks
# ========================================================================================
def symbolic_checks():
    print("\n== S: symbolic checks ==")
    al, eps, Om, c, r, rho = sp.symbols('alpha epsilon Omega c r rho', real=True)
    d, d1, X3, d3 = sp.symbols('d d1 X3 d3', real=True)
    Phi = al + sp.pi / 2
    # contact solution (3.2)
    U = d * al * sp.sin(al) + d1 * sp.sin(al) + X3 / r * sp.cos(al) - 1
    V = d * al * sp.cos(al) + d1 * sp.cos(al) - X3 / r * sp.sin(al)
    W = -d * sp.tan(eps) * al + d3
    Up, Vp, Wp = [sp.diff(f, al) for f in (U, V, W)]
    # rolling without slip Z_i = 0, (2.1) with beta = 0, Xdot = c(cos eps, sin eps, 0),
    # thetadot = Omega, u_t = Omega U' (alpha = phi + Omega t - pi/2)
    Z1 = c * sp.cos(eps) * sp.cos(Phi) + r * (Om * Up - Om * V)
    Z2 = c * sp.sin(eps) + r * Om * Wp
    Z3 = c * sp.cos(eps) * sp.sin(Phi) - r * (Om * Vp + Om * (1 + U))
    sub = {d: c * sp.cos(eps) / (r * Om)}
    ok = all(sp.simplify(Z.subs(sub)) == 0 for Z in (Z1, Z2, Z3))
    check("S1 (3.2) solves the no-slip conditions (3.1) for any d1, d3, X3", ok)
    ext = sp.simplify(((1 + U + Vp) ** 2 + (V - Up) ** 2 + Wp ** 2).subs(sub))
    check("S2 (1.4) in the contact <=> d = cos eps <=> c = r Omega",
          sp.simplify(ext - (c / (r * Om)) ** 2) == 0, "(1+U+V')^2+(V-U')^2+W'^2 = (c/(r Omega))^2")
    # contact line (3.3): inertial position of a material point is constant in time
    t, phi = sp.symbols('t phi', real=True)
    subs_c = {d: sp.cos(eps), c: r * Om}
    xi1 = c * sp.cos(eps) * t - r * ((1 + U) * sp.sin(al) + V * sp.cos(al))
    xi2 = c * sp.sin(eps) * t + r * W
    xi3 = -r * ((1 + U) * sp.cos(al) - V * sp.sin(al)) + X3
    mat = {al: phi + Om * t - sp.pi / 2}
    okc = all(sp.simplify(sp.diff(x.subs(subs_c).subs(mat), t)) == 0 for x in (xi1, xi2))
    okc = okc and sp.simplify(xi3.subs(subs_c)) == 0
    check("S3 (3.3): contact material points are at rest, xi3 = 0", okc)
    xi1s = sp.simplify(xi1.subs(subs_c))
    check("S3b xi1 = c cos(eps) t - c cos(eps) alpha/Omega - r d1 (3.3)",
          sp.simplify(xi1s - (r * Om * sp.cos(eps) * t - r * sp.cos(eps) * al - r * d1)) == 0)

    # ---- free-arc equations from the Lagrangian, (3.4)
    Uf, Vf, Wf = [sp.Function(n)(al) for n in ('U', 'V', 'W')]
    u, ut, v, vt, w, wt = sp.symbols('u u_t v v_t w w_t')
    Z1s = c * sp.cos(eps) * sp.cos(Phi) + r * (ut - v * Om)
    Z2s = c * sp.sin(eps) + r * wt
    Z3s = c * sp.cos(eps) * sp.sin(Phi) - r * (vt + Om * (1 + u))
    Lag = sp.Rational(1, 2) * rho * r * (Z1s ** 2 + Z2s ** 2 + Z3s ** 2)
    steady = {u: Uf, v: Vf, w: Wf, ut: Om * Uf.diff(al), vt: Om * Vf.diff(al), wt: Om * Wf.diff(al)}

    def EL(q, qt):
        # dL/dq - d/dt dL/dq_t; on steady fields d/dt = Omega d/dalpha (Phi = alpha + pi/2)
        return sp.simplify(sp.diff(Lag, q).subs(steady) - Om * sp.diff(sp.diff(Lag, qt).subs(steady), al))

    g0 = rho * r ** 3 * Om ** 2
    Eu, Ev, Ew = EL(u, ut), EL(v, vt), EL(w, wt)
    pu = g0 * (1 + Uf - Uf.diff(al, 2) + 2 * Vf.diff(al))
    pv = g0 * (Vf - Vf.diff(al, 2) - 2 * Uf.diff(al))
    pw = -g0 * Wf.diff(al, 2)
    check("S4 inertia terms of (3.4): u: g0(1+U-U''+2V'), v: g0(V-V''-2U'), w: -g0 W''",
          all(sp.simplify(a - b) == 0 for a, b in ((Eu, pu), (Ev, pv), (Ew, pw))),
          "(speed c drops out: only Omega enters)")

    # ---- linearisation: lambda = n0 - g0 + nu, U = -V'
    n0, n1, n2, n3, n12, G0 = sp.symbols('n0 n1 n2 n3 n12 g0')
    nu = sp.Function('nu')(al)
    Vv = sp.Function('V')(al)
    Uu = -Vv.diff(al)
    Ww = sp.Function('W')(al)
    lam = n0 - G0 + nu
    eu = (G0 * (1 + Uu - Uu.diff(al, 2) + 2 * Vv.diff(al)) - n0 - n1 * Uu + n12 * Vv.diff(al)
          + lam * (1 + Uu + Vv.diff(al)) + lam * (Vv.diff(al) - Uu.diff(al, 2)) + lam.diff(al) * (Vv - Uu.diff(al)))
    ev = (G0 * (Vv - Vv.diff(al, 2) - 2 * Uu.diff(al)) - n2 * Vv - n12 * Uu.diff(al)
          - lam.diff(al) * (1 + Uu + Vv.diff(al)) - lam * (Uu.diff(al) + Vv.diff(al, 2)) + lam * (Vv - Uu.diff(al)))
    ew = G0 * Ww.diff(al, 2) + n3 * Ww + lam.diff(al) * Ww.diff(al) + lam * Ww.diff(al, 2)
    k = sp.Symbol('k')

    def lin(e):
        e = e.subs({nu: k * nu, Vv: k * Vv, Ww: k * Ww}).doit()
        return sp.expand(sp.series(e, k, 0, 2).removeO().coeff(k, 1))
    eu1, ev1, ew1 = lin(eu), lin(ev), lin(ew)
    eu0 = sp.simplify(eu.subs({nu: 0, Vv: 0}).doit())
    nu_sol = sp.solve(eu1, nu)[0]
    check("S5 zeroth order of the u-equation vanishes with lambda = n0 - g0 (tension g0 - n0)",
          sp.simplify(eu0) == 0)
    check("S6 g0 cancels from the linearised free-arc equations",
          all(sp.diff(e, G0) == 0 for e in (sp.expand(eu1), sp.expand(ev1), sp.expand(ew1))))
    check("S7 tension nu = -(n1+n12)V' - n0(V'+V''')",
          sp.simplify(nu_sol - (-(n1 + n12) * Vv.diff(al) - n0 * (Vv.diff(al) + Vv.diff(al, 3)))) == 0)
    v4 = sp.simplify(ev1.subs(nu, nu_sol).doit())
    target = -(n0 * Vv.diff(al, 4) + (2 * n0 + n1 + 2 * n12) * Vv.diff(al, 2) + (n0 - n2) * Vv)
    check("S8 in-plane free arc: n0 V'''' + (2n0+n1+2n12) V'' + (n0-n2) V = 0",
          sp.simplify(v4 - target) == 0 or sp.simplify(v4 + target) == 0)
    check("S9 lateral free arc: n0 W'' + n3 W = 0", sp.simplify(ew1 - (n0 * Ww.diff(al, 2) + n3 * Ww)) == 0)

    # roots: numeric
    Dn = np.array([D1, -D1, D3, -D3])
    res = max(abs(N0 * x ** 4 + (2 * N0 + N1 + 2 * N12) * x ** 2 + (N0 - N2)) for x in Dn)
    check("S10 corrected roots (E3.1) solve the characteristic equation", res < 1e-6 * N1,
          f"D1={D1:.6f} D3={D3:.6f} gamma={GAM:.6f} nbar={NBAR:.5f}")
    # printed (3.5) with +nbar: rigid translation test (n1 = n2 = n12 = 0 -> D = +-i)
    d1t, d3t, nb = roots(n0=-1.0, n1=0.0, n2=0.0, n12=0.0)
    check("S11 rigid translation (n1=n2=n12=0): corrected roots are +-i", abs(d1t - 1j) < 1e-12 and abs(d3t - 1j) < 1e-12)
    # Vandermonde (3.8)
    rng = np.random.default_rng(1)
    a = rng.normal(size=4)
    M = np.array([[x ** m for x in Dn] for m in range(4)])
    Wk = np.linalg.solve(M, a)
    pr = []
    for kk, x in enumerate(Dn):
        den = np.prod([Dn[i] - x for i in range(4) if i != kk])
        pr.append((a[0] / x * D1 ** 2 * D3 ** 2 + a[1] * (D1 ** 2 + D3 ** 2 - x ** 2) - a[2] * x - a[3]) / den)
    check("S12 (3.8) inverts the Vandermonde system (3.7)", np.allclose(Wk, pr, rtol=1e-10))

    # ---- section 4 kinematics
    om, R, dl = sp.symbols('omega R delta', real=True)
    kap = om / Om
    W4 = R / r - sp.cos(kap * al + dl) / kap
    U4 = sp.sin(kap * al + dl) / kap * sp.sin(al) + X3 / r * sp.cos(al) - 1
    V4 = sp.sin(kap * al + dl) / kap * sp.cos(al) - X3 / r * sp.sin(al)
    e1 = Om * U4.diff(al) - Om * V4 + om * W4 * sp.sin(al) - R / r * om * sp.sin(al)
    e2 = Om * W4.diff(al) - om * (1 + U4) * sp.sin(al) - om * V4 * sp.cos(al)
    e3 = Om * V4.diff(al) + Om * (1 + U4) + om * W4 * sp.cos(al) - R / r * om * sp.cos(al)
    check("S13 (4.5)-(4.6) solve (4.2)", all(sp.simplify(e) == 0 for e in (e1, e2, e3)))
    ext4 = sp.simplify((1 + U4 + V4.diff(al)) ** 2 + (V4 - U4.diff(al)) ** 2 + W4.diff(al) ** 2)
    check("S14 (4.4)/(1.4) hold exactly for (4.5)-(4.6)", sp.simplify(ext4 - 1) == 0)
    check("S15 first integral (4.3)", sp.simplify((1 + U4) * sp.cos(al) - V4 * sp.sin(al) - X3 / r) == 0)
    # (4.2) itself from Z_i = 0 with beta = omega t, X = (R sin wt, -R cos wt)
    Z1c = R * om * sp.cos(Phi) + r * (Om * Uf.diff(al) - Om * Vf - om * Wf * sp.cos(Phi))
    Z2c = r * (Om * Wf.diff(al) + om * (1 + Uf) * sp.cos(Phi) - om * Vf * sp.sin(Phi))
    Z3c = R * om * sp.sin(Phi) + r * (-Om * Vf.diff(al) - Om * (1 + Uf) - om * Wf * sp.sin(Phi))
    p42 = [Om * Uf.diff(al) - Om * Vf + om * Wf * sp.sin(al) - R / r * om * sp.sin(al),
           Om * Wf.diff(al) - om * (1 + Uf) * sp.sin(al) - om * Vf * sp.cos(al),
           Om * Vf.diff(al) + Om * (1 + Uf) + om * Wf * sp.cos(al) - R / r * om * sp.cos(al)]
    ok42 = (sp.simplify(Z1c / r - p42[0]) == 0 and sp.simplify(Z2c / r - p42[1]) == 0
            and sp.simplify(Z3c / r + p42[2]) == 0)
    check("S16 (4.2) = no-slip Z_i = 0 on the circle", ok42)
    # (4.7): contact points at rest
    beta = om * t
    rho1 = -r * ((1 + U4) * sp.sin(al) + V4 * sp.cos(al))
    rho2 = r * W4
    x1 = R * sp.sin(beta) + rho1 * sp.cos(beta) - rho2 * sp.sin(beta)
    x2 = -R * sp.cos(beta) + rho1 * sp.sin(beta) + rho2 * sp.cos(beta)
    x1s = sp.simplify(sp.expand_trig(x1))
    ok47 = sp.simplify(x1 - r / kap * sp.sin(beta - kap * al - dl)) == 0 and \
        sp.simplify(x2 + r / kap * sp.cos(beta - kap * al - dl)) == 0
    ok47b = all(sp.simplify(sp.diff(x.subs(al, phi + Om * t - sp.pi / 2), t)) == 0 for x in (x1, x2))
    check("S17 (4.7) contact arc of radius r Omega/omega about O, material at rest", ok47 and ok47b)
    # yaw inertia of the free tread: lateral load on the circle
    Z1y = R * om * sp.cos(Phi) + r * (ut - v * Om - om * w * sp.cos(Phi))
    Z2y = r * (wt + om * (1 + u) * sp.cos(Phi) - om * v * sp.sin(Phi))
    Z3y = R * om * sp.sin(Phi) + r * (-vt - Om * (1 + u) - om * w * sp.sin(Phi))
    Ly = sp.Rational(1, 2) * rho * r * (Z1y ** 2 + Z2y ** 2 + Z3y ** 2)
    Ewy = sp.diff(Ly, w).subs(steady) - Om * sp.diff(sp.diff(Ly, wt).subs(steady), al)
    # zeroth order in U, V and first order in omega, with R omega = r Omega (delta1 = 0)
    Ewy0 = Ewy.subs({Uf: 0, Vf: 0}).doit().subs(R, r * Om / om)
    load = sp.series(sp.expand(Ewy0.subs(Wf, 0).doit()), om, 0, 2).removeO()
    cW2 = sp.expand(Ewy0).coeff(Wf.diff(al, 2))
    check("S18 circle, free tread lateral inertia: -g0 W'' - g0 kappa (1 - 2 cos alpha) + O(omega^2, omega W)",
          sp.simplify(load + rho * r ** 3 * Om * om * (1 - 2 * sp.cos(al))) == 0 and sp.simplify(cW2 + g0) == 0,
          f"load = {sp.simplify(load)}")

# ========================================================================================
# A. exact linear straight-rolling problem, algebraic
# ========================================================================================
class Edges:
    def __init__(self, a1, a2):
        self.a1, self.a2 = a1, a2
        self.fa, self.fb = a2, 2 * np.pi + a1      # free arc [fa, fb]


def vbasis(x, ed, m):
    """m-th derivative of the 4 in-plane basis functions at x (free arc, edge-centred)."""
    out = []
    for D in (D1, D3):
        out.append((-D) ** m * np.exp(-D * (x - ed.fa)))
        out.append(D ** m * np.exp(-D * (ed.fb - x)))
    return np.array(out)


def contact_inplane(al, ce):
    """U, V, U', V', U'', V'' of (3.2) as (const, coeff_d1, coeff_d2)."""
    s, c = np.sin(al), np.cos(al)
    U = (ce * al * s + c - 1, s, -c)
    V = (ce * al * c - s, c, s)
    Up = (ce * (s + al * c) - s, c, s)
    Vp = (ce * (c - al * s) - c, -s, c)
    return U, V, Up, Vp


NI = 10   # in-plane unknowns: p1 q1 p3 q3 d1 d2 nu11 nu12 nu31 nu32
I_D1, I_D2, I_N11, I_N12, I_N31, I_N32 = 4, 5, 6, 7, 8, 9


def inplane_solve(a1, a2, eps, g0):
    ed = Edges(a1, a2)
    ce = np.cos(eps)
    A = np.zeros((NI, NI))
    b = np.zeros(NI)
    row = 0
    for kk, (ak, xf, sg) in enumerate(((a1, ed.fb, +1.0), (a2, ed.fa, -1.0))):
        iv1, iv3 = (I_N11, I_N31) if kk == 0 else (I_N12, I_N32)
        Vf = [np.zeros(NI) for _ in range(4)]
        for m in range(4):
            Vf[m][:4] = vbasis(xf, ed, m)
        Uf, Upf = -Vf[1], -Vf[2]
        nuf = -(N1 + N12) * Vf[1] - N0 * (Vf[1] + Vf[3])
        Uc, Vc, Upc, Vpc = contact_inplane(ak, ce)

        def form(t):
            f = np.zeros(NI)
            f[I_D1], f[I_D2] = t[1], t[2]
            return f, t[0]
        (fUc, cU), (fVc, cV), (fUpc, cUp), (fVpc, cVp) = map(form, (Uc, Vc, Upc, Vpc))
        # continuity of V and U
        A[row] = Vf[0] - fVc; b[row] = cV; row += 1
        A[row] = Uf - fUc; b[row] = cU; row += 1
        # jump of U' (3.6) line 1:  g0[U']_k + s_k (n0-g0)(V-U')_f - r nu1k = 0,  [.]_k = s_k(c - f)
        f = g0 * sg * (fUpc - Upf) + sg * (N0 - g0) * (Vf[0] - Upf)
        f[iv1] -= R_T
        A[row] = f; b[row] = -g0 * sg * cUp; row += 1
        # jump of V' (3.6) line 2:  g0[V']_k - s_k (n0 - g0 + nu_f) + r nu3k = 0
        f = g0 * sg * (fVpc - Vf[1]) - sg * nuf
        f[iv3] += R_T
        A[row] = f; b[row] = -g0 * sg * cVp + sg * (N0 - g0); row += 1
        # (2.5): nu1k cos(alpha_k) + nu3k sin(alpha_k) = 0
        f = np.zeros(NI); f[iv1] = np.cos(ak); f[iv3] = np.sin(ak)
        A[row] = f; b[row] = 0.0; row += 1
    z = np.linalg.solve(A, b)
    return InPlane(ed, z, eps, g0)


class InPlane:
    def __init__(self, ed, z, eps, g0):
        self.ed, self.z, self.eps, self.g0 = ed, z, eps, g0
        self.d1, self.d2 = z[I_D1], z[I_D2]
        self.nu1 = np.array([z[I_N11], z[I_N12]])
        self.nu3 = np.array([z[I_N31], z[I_N32]])

    # fields
    def V_free(self, x, m=0):
        return np.array([vbasis(xx, self.ed, m) @ self.z[:4] for xx in np.atleast_1d(x)])

    def contact(self, al):
        ce = np.cos(self.eps)
        U = ce * al * np.sin(al) + self.d1 * np.sin(al) + (1 - self.d2) * np.cos(al) - 1
        V = ce * al * np.cos(al) + self.d1 * np.cos(al) - (1 - self.d2) * np.sin(al)
        Up = ce * (np.sin(al) + al * np.cos(al)) + self.d1 * np.cos(al) - (1 - self.d2) * np.sin(al)
        Vp = ce * (np.cos(al) - al * np.sin(al)) - self.d1 * np.sin(al) - (1 - self.d2) * np.cos(al)
        return U, V, Up, Vp

    def mu(self, al):
        U, V, Up, Vp = self.contact(al)
        mu1 = (N0 + N1 * U - N12 * Vp) / R_T
        mu3 = -(N2 * V + N12 * Up) / R_T
        return mu1, mu3

    def resultants(self):
        a1, a2 = self.ed.a1, self.ed.a2
        m1 = lambda x: self.mu(x)[0]
        m3 = lambda x: self.mu(x)[1]
        F1 = -(quad(lambda x: -m1(x) * np.sin(x) + m3(x) * np.cos(x), a1, a2)
               + sum(-self.nu1[k] * np.sin(ak) + self.nu3[k] * np.cos(ak) for k, ak in enumerate((a1, a2))))
        P = -(quad(lambda x: m1(x) * np.cos(x) + m3(x) * np.sin(x), a1, a2)
              + sum(self.nu1[k] * np.cos(ak) + self.nu3[k] * np.sin(ak) for k, ak in enumerate((a1, a2))))

        def s3(x):
            U, V, _, _ = self.contact(x)
            return m1(x) * V + m3(x) * (1 + U)
        M2 = R_T * quad(s3, a1, a2)
        for k, ak in enumerate((a1, a2)):
            U, V, _, _ = self.contact(ak)
            M2 += R_T * (self.nu1[k] * V + self.nu3[k] * (1 + U))
        return F1, P, M2

    def ring_resultants(self):
        """Sidewall forces on the whole tread (D3.14): F1, P, M2 by the ring route."""
        def integrand(al, U, V, Up, Vp):
            Qu = -N0 - N1 * U + N12 * Vp
            Qv = -N2 * V - N12 * Up
            e1 = np.array([-np.sin(al), 0 * al, -np.cos(al)])    # eta1 (beta = 0)
            e3 = np.array([np.cos(al), 0 * al, -np.sin(al)])     # eta3
            f = (Qu * e1 - Qv * e3) / R_T
            rho_ = R_T * ((1 + U) * e1 - V * e3)
            m2 = rho_[2] * f[0] - rho_[0] * f[2]
            return f[0], f[2], m2

        def cint(k):
            return quad(lambda x: integrand(x, *self.contact(x))[k], self.ed.a1, self.ed.a2)

        def fint(k):
            def g(x):
                V = self.V_free(x, 0); Vp = self.V_free(x, 1); Vpp = self.V_free(x, 2)
                return integrand(x, -Vp, V, -Vpp, Vp)[k]
            return quad_long(g, self.ed.fa, self.ed.fb)
        F1 = cint(0) + fint(0)
        P = -(cint(1) + fint(1))
        M2 = cint(2) + fint(2)
        return F1, P, M2


NL = 5   # lateral unknowns: P Q d3 nu21 nu22


def wbasis(x, ed, m):
    return np.array([(-GAM) ** m * np.exp(-GAM * (x - ed.fa)), GAM ** m * np.exp(-GAM * (ed.fb - x))])


def lateral_solve(ip, closure="leading", F2_given=None):
    """Lateral problem for the in-plane state ip.  closure: 'leading' (W' continuous at the
    leading edge alpha1) or 'paper' (F2 prescribed, the paper's reading)."""
    ed, eps, g0 = ip.ed, ip.eps, ip.g0
    s = np.sin(eps)
    A = np.zeros((NL, NL)); b = np.zeros(NL); row = 0
    for kk, (ak, xf, sg) in enumerate(((ed.a1, ed.fb, +1.0), (ed.a2, ed.fa, -1.0))):
        Wf = np.zeros(NL); Wf[:2] = wbasis(xf, ed, 0)
        Wpf = np.zeros(NL); Wpf[:2] = wbasis(xf, ed, 1)
        # continuity: W_f = -s alpha_k + d3
        f = Wf.copy(); f[2] -= 1.0
        A[row] = f; b[row] = -s * ak; row += 1
        # jump (3.6) line 3: g0[W']_k - s_k(n0-g0) W'_f - r nu2k = 0, [W']_k = s_k(W'_c - W'_f), W'_c = -s
        f = -g0 * sg * Wpf - sg * (N0 - g0) * Wpf
        f[3 + kk] -= R_T
        A[row] = f; b[row] = g0 * sg * s; row += 1
    if closure == "leading":
        f = np.zeros(NL); f[:2] = wbasis(ed.fb, ed, 1)
        A[row] = f; b[row] = -s
    else:
        # F2 = -nu21 - nu22 - int mu2 = -nu21 - nu22 - (n3/r)[d3 (a2-a1) - s (a2^2-a1^2)/2]
        f = np.zeros(NL); f[3] = -1; f[4] = -1; f[2] = -N3 / R_T * (ed.a2 - ed.a1)
        A[row] = f; b[row] = F2_given - N3 / R_T * s * (ed.a2 ** 2 - ed.a1 ** 2) / 2
    z = np.linalg.solve(A, b)
    return Lateral(ip, z)


class Lateral:
    def __init__(self, ip, z):
        self.ip, self.z = ip, z
        self.d3, self.nu2 = z[2], z[3:5]
        self.s = np.sin(ip.eps)

    def W_free(self, x, m=0):
        return np.array([wbasis(xx, self.ip.ed, m) @ self.z[:2] for xx in np.atleast_1d(x)])

    def Wc(self, al):
        return -self.s * al + self.d3

    def kinks(self):
        ed = self.ip.ed
        return (self.W_free(ed.fb, 1)[0] + self.s, self.W_free(ed.fa, 1)[0] + self.s)  # W'_f - W'_c

    def resultants(self):
        ip, ed = self.ip, self.ip.ed
        a1, a2 = ed.a1, ed.a2
        F2 = -quad(lambda x: N3 * self.Wc(x) / R_T, a1, a2) - self.nu2.sum()

        def s4(x):
            U, V, _, _ = ip.contact(x)
            mu1, mu3 = ip.mu(x)
            mu2 = N3 * self.Wc(x) / R_T
            W = self.Wc(x)
            return -mu1 * W * np.sin(x) + mu2 * ((1 + U) * np.sin(x) + V * np.cos(x)) + mu3 * W * np.cos(x)
        M3 = R_T * quad(s4, a1, a2)
        for k, ak in enumerate((a1, a2)):
            U, V, _, _ = ip.contact(ak)
            W = self.Wc(ak)
            M3 += R_T * (-ip.nu1[k] * W * np.sin(ak) + self.nu2[k] * ((1 + U) * np.sin(ak) + V * np.cos(ak))
                         + ip.nu3[k] * W * np.cos(ak))
        return F2, M3

    def m3_linear(self):
        """M3 of the consistent linear theory (D3.18): zeroth-order in-plane state (tension -n0/r,
        flat contact with lever r alpha, circular free arc with lever r sin alpha)."""
        ed = self.ip.ed
        mc = quad(lambda x: (N3 * x - N0 * np.sin(x)) * self.Wc(x), ed.a1, ed.a2)
        mf = quad_long(lambda x: (N3 - N0) * self.W_free(x) * np.sin(x), ed.fa, ed.fb)
        return mc + mf

    def ring_resultants(self):
        """F2 = -(n3/r) oint W; M3 = moment of the sidewall forces on the tread (full fields)."""
        ip, ed = self.ip, self.ip.ed

        def m3(al, U, V, Up, Vp, W):
            Qu = -N0 - N1 * U + N12 * Vp
            Qv = -N2 * V - N12 * Up
            Qw = -N3 * W
            f1 = (Qu * (-np.sin(al)) - Qv * np.cos(al)) / R_T
            f2 = Qw / R_T
            rho1 = R_T * (-(1 + U) * np.sin(al) - V * np.cos(al))
            rho2 = R_T * W
            return rho1 * f2 - rho2 * f1
        F2 = -N3 / R_T * (quad(self.Wc, ed.a1, ed.a2) + quad_long(lambda x: self.W_free(x), ed.fa, ed.fb))
        M3 = quad(lambda x: m3(x, *ip.contact(x), self.Wc(x)), ed.a1, ed.a2)
        M3 += quad_long(lambda x: m3(x, -ip.V_free(x, 1), ip.V_free(x), -ip.V_free(x, 2), ip.V_free(x, 1),
                                     self.W_free(x)), ed.fa, ed.fb)
        return F2, M3


def solve_edges(P, F1, eps, g0, guess=None):
    """Edges (alpha1, alpha2) such that the exact resultants give the inputs (P, F1)."""
    if guess is None:
        L = -P * R_T / N0
        guess = (-L / 2, L / 2)

    def res(x):
        ip = inplane_solve(x[0], x[1], eps, g0)
        F1c, Pc, _ = ip.resultants()
        return [(Pc - P) / 1000.0, (F1c - F1) / 1000.0]
    x, info, ier, msg = fsolve(res, guess, full_output=True, xtol=1e-13)
    if ier != 1:
        raise RuntimeError(msg)
    return inplane_solve(x[0], x[1], eps, g0)


# ========================================================================================
# B. the same problem as a BVP
# ========================================================================================
def inplane_bvp(a1, a2, eps, g0, ip_guess):
    ed = Edges(a1, a2)
    ce = np.cos(eps)
    L = ed.fb - ed.fa
    c4 = (2 * N0 + N1 + 2 * N12) / N0
    c0 = (N0 - N2) / N0

    def f(x, y, p):
        return np.vstack([y[1], y[2], y[3], -c4 * y[2] - c0 * y[0]])

    def edge(yv, ak, sg, p):
        d1, d2 = p
        V, Vp, Vpp, Vppp = yv
        U, Up = -Vp, -Vpp
        nu = -(N1 + N12) * Vp - N0 * (Vp + Vppp)
        s, c = np.sin(ak), np.cos(ak)
        Uc = ce * ak * s + d1 * s + (1 - d2) * c - 1
        Vc = ce * ak * c + d1 * c - (1 - d2) * s
        Upc = ce * (s + ak * c) + d1 * c - (1 - d2) * s
        Vpc = ce * (c - ak * s) - d1 * s - (1 - d2) * c
        nu1 = (g0 * sg * (Upc - Up) + sg * (N0 - g0) * (V - Up)) / R_T
        nu3 = -(g0 * sg * (Vpc - Vp) - sg * (N0 - g0 + nu)) / R_T
        return [V - Vc, U - Uc, nu1 * c + nu3 * s]

    def bc(ya, yb, p):
        return np.array(edge(yb, a1, +1.0, p) + edge(ya, a2, -1.0, p))
    x = np.linspace(0, L, 400)
    xx = ed.fa + x
    y0 = np.vstack([ip_guess.V_free(xx, m) for m in range(4)]) * 0.0 + 1e-3
    sol = solve_bvp(f, bc, x, y0, p=[0.0, 0.0], tol=1e-9, max_nodes=200000)
    return sol


def lateral_bvp(ip):
    ed = ip.ed
    s = np.sin(ip.eps)
    L = ed.fb - ed.fa

    def f(x, y, p):
        return np.vstack([y[1], GAM ** 2 * y[0]])

    def bc(ya, yb, p):
        d3 = p[0]
        return np.array([ya[0] - (-s * ed.a2 + d3), yb[0] - (-s * ed.a1 + d3), yb[1] + s])
    x = np.linspace(0, L, 400)
    sol = solve_bvp(f, bc, x, np.zeros((2, x.size)), p=[0.0], tol=1e-10, max_nodes=200000)
    return sol


# ========================================================================================
# D. closed forms for the lateral problem (zeroth-order geometry)
# ========================================================================================
def lateral_closed(a1, a2):
    ell = (a2 - a1) / 2
    h = np.pi - ell
    cth = 1 / np.tanh(GAM * h)
    a = R_T * ell
    CF = 2 * CY * (SIGMA + a * cth) ** 2
    CM = 2 * (-N0 * np.sin(ell) * (1 + GAM * ell * cth) + N3 * ell ** 3 / 3)   # about C, centred contact
    return CF, CM


def string_values(a):
    CF = 2 * CY * (SIGMA + a) ** 2
    CM = 2 * CY * a * (SIGMA ** 2 + SIGMA * a + a ** 2 / 3)
    return CF, CM


# ========================================================================================
# E. first-order closed forms (3.9)-(3.11)
# ========================================================================================
def th(x):
    return np.tanh(np.pi * x)


G13 = D1 * th(D1) - D3 * th(D3)                 # printed definition, (1,3)
G31_printed = D3 * th(D3) - D1 * th(D1)         # printed definition, (3,1) = -G13
G31 = D3 * th(D1) - D1 * th(D3)                 # reading required by the derivation (E3.6)


def Hs(g31):
    H1 = D1 * D3 * G13 / g31
    H2 = (D3 ** 2 - D1 ** 2) * th(D1) * th(D3) / g31
    H3 = D1 * D3 * g31 / G13
    H4 = D1 * D3 * (D3 ** 2 - D1 ** 2) * th(D1) * th(D3) / G13
    H5 = (D3 ** 3 * th(D1) - D1 ** 3 * th(D3)) / g31
    H6 = D1 * D3 * (D1 ** 2 - D3 ** 2) / g31
    return H1, H2, H3, H4, H5, H6


def first_order_system(a1, a2, d1, d2, d3, eps, g0):
    """Solve the paper's first-order scheme: free arc [0, 2pi], edge data a_mj of (3.7) as
    derived (D3.22).  Returns nu11, nu12, nu31, nu32 and the lateral nu21, nu22."""
    ce = np.cos(eps); s = np.sin(eps)
    Dn = np.array([D1, -D1, D3, -D3])
    # unknowns: C1..C4, nu11 nu12 nu31 nu32
    A = np.zeros((8, 8)); b = np.zeros(8)
    row = 0
    for j, (aj, xf) in enumerate(((a1, 2 * np.pi), (a2, 0.0))):
        sgn = (-1) ** (j + 1)     # (-1)^j with j = 1, 2
        e = np.exp(Dn * xf)
        a0 = (ce - 1) * aj + d1
        a1_ = d2
        # a2 = (1-ce) aj - d1 - g0/n0 ce aj - (-1)^j r nu1j/n0
        A[row, :4] = e; b[row] = a0; row += 1
        A[row, :4] = Dn * e; b[row] = a1_; row += 1
        A[row, :4] = Dn ** 2 * e; A[row, 4 + j] = sgn * R_T / N0
        b[row] = (1 - ce) * aj - d1 - g0 / N0 * ce * aj; row += 1
        A[row, :4] = Dn ** 3 * e; A[row, 6 + j] = -sgn * R_T / N0
        b[row] = 1 - (1 + (N1 + N12) / N0) * d2 - g0 / N0 * ce; row += 1
    z = np.linalg.solve(A, b)
    return z[4:]


# ========================================================================================
def main():
    symbolic_checks()

    print("\n== constants ==")
    print(f"D1 = {D1:.6f}, D3 = {D3:.6f}, gamma = {GAM:.6f}, sigma = r/gamma = {SIGMA*1000:.3f} mm, "
          f"c_y = n3/r^3 = {CY:.1f} N/m^2, T0 = -n0/r = {T0:.2f} N")
    print(f"exp(-2 pi D1) = {np.exp(-2*np.pi*D1):.4f} (the slow in-plane mode does not decay over the free arc)")

    # ---------------------------------------------------------------- main case
    P, F1, eps_deg, speed = 3000.0, 0.0, 1.0, 20.0
    for (P, F1, eps_deg, speed) in ((3000.0, 0.0, 1.0, 20.0), (300.0, 0.0, 1.0, 20.0), (300.0, 200.0, 1.0, 20.0)):
        eps = np.radians(eps_deg)
        Om = speed / R_T
        g0 = RHO * R_T ** 3 * Om ** 2
        print(f"\n== A/B/C/D: P = {P:.0f} N, F1 = {F1:.0f} N, eps = {eps_deg} deg, "
              f"c = {speed} m/s (g0 = {g0:.3f} N m) ==")
        ip = solve_edges(P, F1, eps, g0)
        a1, a2 = ip.ed.a1, ip.ed.a2
        F1c, Pc, M2c = ip.resultants()
        lat = lateral_solve(ip)
        F2c, M3c = lat.resultants()
        print(f"alpha1 = {a1:.6f} rad ({np.degrees(a1):.3f} deg), alpha2 = {a2:.6f} rad ({np.degrees(a2):.3f} deg), "
              f"contact length r(a2-a1) = {R_T*(a2-a1)*1000:.1f} mm")
        print(f"d1 = {ip.d1:.6e}, d2 = {ip.d2:.6e} (deflection r d2 = {R_T*ip.d2*1000:.3f} mm), d3 = {lat.d3:.6e}")
        print(f"nu11 = {ip.nu1[0]:.4f}, nu12 = {ip.nu1[1]:.4f}, nu31 = {ip.nu3[0]:.4f}, nu32 = {ip.nu3[1]:.4f}, "
              f"nu21 = {lat.nu2[0]:.4f}, nu22 = {lat.nu2[1]:.4f} N")
        print(f"F1 = {F1c:.6f} N, P = {Pc:.6f} N, M2 = {M2c:.6f} N m, F2 = {F2c:.6f} N, M3 = {M3c:.6f} N m")
        k1, k2 = lat.kinks()
        print(f"lateral kinks W'_f - W'_c: leading {k1:.3e}, trailing {k2:.6e} (rad)")

        # B: BVP
        solb = inplane_bvp(a1, a2, eps, g0, ip)
        check("B1 in-plane BVP converged", solb.status == 0, solb.message)
        xs = np.linspace(0, ip.ed.fb - ip.ed.fa, 9)
        Vb = solb.sol(xs)[0]
        Va = ip.V_free(ip.ed.fa + xs)
        scale = np.max(np.abs(Va))
        check("B2 BVP = algebraic: d1, d2, V on the free arc",
              abs(solb.p[0] - ip.d1) < 1e-7 and abs(solb.p[1] - ip.d2) < 1e-7 and np.max(np.abs(Vb - Va)) < 1e-6 * max(scale, 1e-3),
              f"BVP d1={solb.p[0]:.8e} d2={solb.p[1]:.8e}; max|dV|={np.max(np.abs(Vb-Va)):.2e}")
        soll = lateral_bvp(ip)
        check("B3 lateral BVP converged and d3 agrees", soll.status == 0 and abs(soll.p[0] - lat.d3) < 1e-9,
              f"BVP d3={soll.p[0]:.10e} vs {lat.d3:.10e}")
        # F2 from the BVP: -(n3/r) oint W
        xl = np.linspace(0, ip.ed.fb - ip.ed.fa, 20001)
        Wb = soll.sol(xl)[0]
        F2b = -N3 / R_T * (np.trapezoid(Wb, xl) + quad(lat.Wc, a1, a2))
        check("B4 F2 from the BVP solution", abs(F2b - F2c) < 1e-5 * abs(F2c), f"{F2b:.6f} vs {F2c:.6f}")

        # C: second route, energy identity, speed independence
        F1r, Pr, M2r = ip.ring_resultants()
        F2r, M3r = lat.ring_resultants()
        print(f"ring route: F1 = {F1r:.4f}, P = {Pr:.4f}, M2 = {M2r:.4f}, F2 = {F2r:.4f}, M3 = {M3r:.4f}")
        check("C1 F2: ground route = ring route -(n3/r) oint W (exact identity)", abs(F2r - F2c) < 1e-8 * abs(F2c))
        print(f"   relative differences ground vs ring: F1 {abs(F1r-F1c):.3e} N, P {(Pr-Pc)/Pc:.3e}, "
              f"M2 {abs(M2r-M2c):.3e} N m, M3 {(M3r-M3c)/M3c:.3e}")
        en = M2c + R_T * (F1c * np.cos(eps) + F2c * np.sin(eps))
        print(f"   energy identity M2 + r(F1 cos eps + F2 sin eps) = {en:.4e} N m  (r F2 sin eps = {R_T*F2c*np.sin(eps):.4e})")
        ip0 = inplane_solve(a1, a2, eps, 0.0)
        lat0 = lateral_solve(ip0)
        r0 = ip0.resultants() + lat0.resultants()
        r1 = (F1c, Pc, M2c, F2c, M3c)
        check("C2 speed independence: F1, P, M2, F2, M3 and d1, d2, d3 the same at g0 = 0",
              np.allclose(r0, r1, rtol=1e-9, atol=1e-8) and abs(ip0.d2 - ip.d2) < 1e-12 and abs(lat0.d3 - lat.d3) < 1e-12,
              f"max diff {np.max(np.abs(np.array(r0)-np.array(r1))):.2e}; nu31 {ip0.nu3[0]:.3f} -> {ip.nu3[0]:.3f} N")
        check("C3 nu31 - nu31(g0=0) = -g0 cos(eps) cos(alpha1)/r (tension T0 + rho c^2 handed to the ground)",
              abs(ip.nu3[0] - ip0.nu3[0] + g0 * np.cos(eps) * np.cos(a1) / R_T) < 1e-8)

        # D: closure, closed forms, string
        CF, CM = F2c / np.sin(eps), -M3c / np.sin(eps)
        CFc, CMc = lateral_closed(a1, a2)
        a = R_T * (a2 - a1) / 2
        CFs, CMs = string_values(a)
        print(f"cornering stiffness F2/sin(eps) = {CF:.2f} N/rad; closed form D3.19 {CFc:.2f}; "
              f"string 2c_y(sigma+a)^2 = {CFs:.2f}  (a = {a*1000:.2f} mm)")
        print(f"aligning stiffness -M3/sin(eps) = {CM:.3f} N m/rad; closed form D3.20 {CMc:.3f}; "
              f"string 2c_y a(sigma^2+sigma a+a^2/3) = {CMs:.3f}")
        print(f"pneumatic trail: model {CM/CF*1000:.3f} mm, string {CMs/CFs*1000:.3f} mm; "
              f"paper M3 = n0 sin(eps)(a2-a1) gives {-N0*(a2-a1):.3f} N m/rad")
        check("D1 exact F2 = closed form D3.19 (the contact centre does not enter)", abs(CF - CFc) < 1e-6 * CF)
        M3lin = lat.m3_linear()
        if abs(F1) < 1e-12:
            check("D2 consistent-linear M3 (D3.18, quadrature of the exact W) = closed form D3.20",
                  abs(-M3lin / np.sin(eps) - CMc) < 1e-6 * CMc, f"{-M3lin/np.sin(eps):.4f} vs {CMc:.4f}")
        print(f"   C_M by route: consistent linear {-M3lin/np.sin(eps):.3f}, ground (full fields) {CM:.3f}, "
              f"ring (full fields) {-M3r/np.sin(eps):.3f} N m/rad")
        # validity indicators of the linearisation
        nuf = [-(N1 + N12) * ip.V_free(x, 1)[0] - N0 * (ip.V_free(x, 1)[0] + ip.V_free(x, 3)[0]) for x in (ip.ed.fb, ip.ed.fa)]
        Umax = max(abs(ip.contact(x)[0]) for x in np.linspace(a1, a2, 21))
        print(f"   validity: tension perturbation at the edges nu/|n0| = {nuf[0]/abs(N0):.3f}, {nuf[1]/abs(N0):.3f}; "
              f"n1 max|U_c|/|n0| = {N1*Umax/abs(N0):.3f}; (n1+n12) d2/|n0| = {(N1+N12)*ip.d2/abs(N0):.3f}")
        # paper's reading: any F2 is a steady state for the same eps
        outs = []
        for F2g in (-500.0, 0.0, 500.0):
            lp = lateral_solve(ip, closure="paper", F2_given=F2g)
            F2p, M3p = lp.resultants()
            outs.append((F2g, F2p, lp.d3, M3p, lp.kinks()[0]))
        print("paper's closure (F2 prescribed): F2_in, F2_out, d3, M3, leading kink:")
        for o in outs:
            print("   %9.2f %9.2f %12.5e %10.4f %11.4e" % o)
        check("D3 paper's closure: every F2 gives a state at the same eps (d3 absorbs it)",
              all(abs(o[0] - o[1]) < 1e-8 for o in outs))

    # ---------------------------------------------------------------- long-arc limit
    print("\n== D4: long-free-arc, small-contact limit of the exact lateral problem ==")
    for P in (3.0, 30.0, 100.0, 300.0, 1000.0, 3000.0):
        ip = solve_edges(P, 0.0, np.radians(1.0), 0.0)
        lat = lateral_solve(ip)
        F2c, M3c = lat.resultants()
        a = R_T * (ip.ed.a2 - ip.ed.a1) / 2
        CFs, CMs = string_values(a)
        CF, CM = F2c / np.sin(np.radians(1.0)), -M3c / np.sin(np.radians(1.0))
        print(f"P = {P:7.1f} N: a = {a*1000:8.3f} mm, d2 r = {ip.d2*R_T*1000:8.4f} mm, "
              f"C_F = {CF:10.2f} (string {CFs:10.2f}, ratio {CF/CFs:.5f}), "
              f"C_M = {CM:9.3f} (string {CMs:9.3f}, ratio {CM/CMs:.5f})")
    check("D4 2 c_y sigma^2 = 2 T0 (string identity)", abs(2 * CY * SIGMA ** 2 / (2 * T0) - 1) < 1e-12)

    # ---------------------------------------------------------------- first-order forms
    print("\n== FO: first-order closed forms (3.9)-(3.11) ==")
    H1, H2, H3, H4, H5, H6 = Hs(G31)
    Hp = Hs(G31_printed)
    print(f"G13 = {G13:.6f}, G31 (printed def.) = {G31_printed:.6f}, G31 (required) = {G31:.6f}")
    print("H1..H6 (required G31): " + ", ".join(f"{h:.6f}" for h in (H1, H2, H3, H4, H5, H6)))
    print("H1..H6 (printed G31):  " + ", ".join(f"{h:.6f}" for h in Hp))
    rng = np.random.default_rng(7)
    ok_l1 = ok_l2p = ok_l2c = ok_l3 = ok_l4 = True
    for _ in range(5):
        a1, a2, d1, d2 = rng.normal(scale=0.1, size=4)
        eps = rng.normal(scale=0.1); g0 = abs(rng.normal(scale=50))
        ce = np.cos(eps)
        n11, n12, n31, n32 = first_order_system(a1, a2, d1, d2, 0.0, eps, g0)
        K = 2 * d1 - (1 - ce) * (a1 + a2)
        l1 = R_T / N0 * (n11 + n12); l2 = R_T / N0 * (n11 - n12)
        l3 = R_T / N0 * (n31 + n32); l4 = R_T / N0 * (n31 - n32)
        ok_l1 &= np.isclose(l1, ((1 - ce) * (1 + H1) - g0 / N0 * ce) * (a2 - a1) + 2 * H2 * d2, rtol=1e-8)
        ok_l2p &= np.isclose(l2, K * (1 + H3), rtol=1e-8)
        ok_l2c &= np.isclose(l2, K * (1 + H3) + g0 / N0 * ce * (a1 + a2), rtol=1e-8)
        ok_l3 &= np.isclose(l3, -K * H4, rtol=1e-8)
        ok_l4 &= np.isclose(l4, 2 - 2 * g0 * ce / N0 - 2 * (1 + (N1 + N12) / N0 + H5) * d2 - (1 - ce) * H6 * (a2 - a1), rtol=1e-8)
    check("FO1 (3.9) line 1 with G31 = D3 th(pi D1) - D1 th(pi D3)", ok_l1)
    check("FO2 (3.9) line 2 as printed is NOT satisfied (term g0 cos(eps)(a1+a2)/n0 missing)", not ok_l2p)
    check("FO3 (3.9) line 2 corrected: + (g0/n0) cos(eps)(alpha1+alpha2)", ok_l2c)
    check("FO4 (3.9) line 3", ok_l3)
    check("FO5 (3.9) line 4", ok_l4)
    # with the printed G31 = -G13 line 1 fails
    H1p, H2p = Hp[0], Hp[1]
    a1, a2, d1, d2, eps, g0 = 0.05, 0.12, 0.01, 0.02, 0.05, 10.0
    n11, n12, n31, n32 = first_order_system(a1, a2, d1, d2, 0.0, eps, g0)
    l1 = R_T / N0 * (n11 + n12)
    check("FO6 (3.9) line 1 with the printed G_ik definition (G31 = -G13) is NOT satisfied",
          not np.isclose(l1, ((1 - np.cos(eps)) * (1 + H1p) - g0 / N0 * np.cos(eps)) * (a2 - a1) + 2 * H2p * d2))
    # d2 vs contact length: exact vs first-order corrected vs printed (4.8)
    print("vertical: first order d2 = (a2-a1)/(2 H2) [corrected]; (4.8) prints -(a2-a1)/(2 H2)")
    for P in (3.0, 30.0, 300.0, 3000.0):
        ip = solve_edges(P, 0.0, 0.0, 0.0)
        L = ip.ed.a2 - ip.ed.a1
        print(f"  P = {P:7.1f}: exact a2-a1 = {L:.6f} (first order -Pr/n0 = {-P*R_T/N0:.6f}); "
              f"exact d2 = {ip.d2:.6e}, first-order d2 = {L/(2*H2):.6e}")
    ip = solve_edges(3.0, 0.0, 0.0, 0.0)
    L = ip.ed.a2 - ip.ed.a1
    check("FO7 small load: exact d2 -> (a2-a1)/(2H2), a2-a1 -> -Pr/n0",
          abs(ip.d2 / (L / (2 * H2)) - 1) < 2e-2 and abs(L / (-3.0 * R_T / N0) - 1) < 2e-2,
          f"ratios {ip.d2/(L/(2*H2)):.5f}, {L/(-3.0*R_T/N0):.5f}")
    # F1 relations: exact at small load and small F1 vs first order
    for g0 in (0.0, 200.0):
        ip = solve_edges(3.0, 0.5, np.radians(1.0), g0)
        F1c, Pc, M2c = ip.resultants()
        K = 2 * ip.d1 - (1 - np.cos(np.radians(1.0))) * (ip.ed.a1 + ip.ed.a2)
        s12 = ip.ed.a1 + ip.ed.a2
        print(f"  g0 = {g0:5.1f}: F1 = {F1c:.4f}; (n0/r) H4 K = {N0/R_T*H4*K:.4f}; alpha1+alpha2 = {s12:.6e}; "
              f"-(1+H3) r F1/(n0 H4) = {-(1+H3)*R_T*F1c/(N0*H4):.6e}; printed (3.11) with speed factor "
              f"{-(1+H3)*R_T*F1c/(N0*H4)/(1-g0*np.cos(np.radians(1.0))/N0):.6e}; M2 = {M2c:.5f}, -rF1 = {-R_T*F1c:.5f}")
    ipa = solve_edges(3.0, 0.5, np.radians(1.0), 0.0)
    ipb = solve_edges(3.0, 0.5, np.radians(1.0), 200.0)
    check("FO8 alpha1+alpha2 does not depend on speed (printed (3.11) factor (1-g0 cos eps/n0)^-1 is spurious)",
          abs((ipa.ed.a1 + ipa.ed.a2) - (ipb.ed.a1 + ipb.ed.a2)) < 1e-10)
    s12 = ipa.ed.a1 + ipa.ed.a2
    check("FO9 small load: alpha1+alpha2 -> -(1+H3) r F1/(n0 H4)", abs(s12 / (-(1 + H3) * R_T * 0.5 / (N0 * H4)) - 1) < 5e-2,
          f"ratio {s12/(-(1+H3)*R_T*0.5/(N0*H4)):.4f}")
    # lateral first-order (3.9) lines 5-6 and (3.11) d3
    a1, a2, d3, eps, g0 = -0.04, 0.05, 0.003, 0.02, 30.0
    s = np.sin(eps)
    B = (2 * d3 - s * (a1 + a2)) / (2 * np.cosh(np.pi * GAM))
    E = s * (a2 - a1) / (2 * np.sinh(np.pi * GAM))
    Wp0 = GAM * (-B * np.sinh(np.pi * GAM) + E * np.cosh(np.pi * GAM))     # W'_f(0), edge 2
    Wp2 = GAM * (B * np.sinh(np.pi * GAM) + E * np.cosh(np.pi * GAM))      # W'_f(2pi), edge 1
    nu21 = (g0 * (-s) - N0 * Wp2) / R_T
    nu22 = (N0 * Wp0 - g0 * (-s)) / R_T
    l5 = R_T / N0 * (nu21 + nu22); l6 = R_T / N0 * (nu21 - nu22)
    ok5 = np.isclose(l5, GAM * np.tanh(np.pi * GAM) * (s * (a1 + a2) - 2 * d3))
    ok6 = np.isclose(l6, -2 * g0 * s / N0 - GAM * s / np.tanh(np.pi * GAM) * (a2 - a1))
    check("FO10 (3.9) lines 5, 6 (lateral)", ok5 and ok6)
    F2 = -(nu21 + nu22)
    d3_printed = 0.5 * (R_T * F2 / (np.tanh(np.pi * GAM) * N0) + s * (a1 + a2))
    d3_corr = 0.5 * (R_T * F2 / (np.tanh(np.pi * GAM) * N0 * GAM) + s * (a1 + a2))
    check("FO11 (3.11) 2d3 needs 1/gamma on the F2 term", np.isclose(d3_corr, d3) and not np.isclose(d3_printed, d3),
          f"d3 = {d3}, corrected {d3_corr:.6g}, printed {d3_printed:.6g}")

    # ---------------------------------------------------------------- section 4
    print("\n== F: circle, static turn-slip side force vs aligning stiffness ==")
    for P in (30.0, 300.0, 3000.0):
        ip = solve_edges(P, 0.0, 0.0, 0.0)
        ed = ip.ed
        # lateral problem with contact W_c = w0 + (r/R) alpha^2/2 (delta = 0), leading-edge closure
        Rc = 50.0
        kap = R_T / Rc
        A = np.zeros((3, 3)); b = np.zeros(3)
        for row, (ak, xf) in enumerate(((ed.a1, ed.fb), (ed.a2, ed.fa))):
            A[row, :2] = wbasis(xf, ed, 0); A[row, 2] = -1; b[row] = kap * ak ** 2 / 2
        A[2, :2] = wbasis(ed.fb, ed, 1); b[2] = kap * ed.a1
        z = np.linalg.solve(A, b)
        Wf = lambda x: np.array([wbasis(xx, ed, 0) @ z[:2] for xx in np.atleast_1d(x)])
        F2 = -N3 / R_T * (quad(lambda x: z[2] + kap * x ** 2 / 2, ed.a1, ed.a2) + quad_long(Wf, ed.fa, ed.fb))
        ipl = lateral_solve(ip)      # eps = 0 -> trivial; use eps = 1 deg for C_M
        ip1 = inplane_solve(ed.a1, ed.a2, np.radians(1.0), 0.0)
        l1 = lateral_solve(ip1)
        CM = -l1.resultants()[1] / np.sin(np.radians(1.0))
        CMr = -l1.ring_resultants()[1] / np.sin(np.radians(1.0))
        ell = (ed.a2 - ed.a1) / 2; a = R_T * ell
        cth = 1 / np.tanh(GAM * (np.pi - ell))
        CFphi = 2 * CY * a * (SIGMA ** 2 + SIGMA * a * cth + a ** 2 / 3)
        CMlin = lateral_closed(ed.a1, ed.a2)[1]
        check(f"F1 P={P:.0f}: turn-slip R F2 = 2c_y a(sigma^2 + sigma a coth + a^2/3) (D4.9)", abs(Rc * F2 / CFphi - 1) < 1e-8)
        print(f"P = {P:6.0f}: turn-slip force R F2 = {Rc*F2:10.3f} N m; C_M: consistent linear {CMlin:10.3f}, "
              f"ground route {CM:10.3f}, ring route {CMr:10.3f} N m/rad; R F2 / C_M(linear) = {Rc*F2/CMlin:.5f}, "
              f"sin(l)/l = {np.sin(ell)/ell:.5f}")

    print("\n%d check(s) failed%s" % (len(FAILS), (": " + ", ".join(FAILS)) if FAILS else ""))
    return 1 if FAILS else 0


if __name__ == "__main__":
    sys.exit(main())
