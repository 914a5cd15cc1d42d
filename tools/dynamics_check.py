#!/usr/bin/env python3
"""Numerical and symbolic checks for docs/derivation-dynamics.md (labels D5.k).

Time-domain model of the Vil'ke & Dvornikov (1998) tyre: free-ring natural frequencies, the
discretisation recommended for the simulator, its step-size limit and cost, and the reference
numbers of the validation plan (relaxation, sinusoidal steer).

Blocks (each prints PASS/FAIL lines and the numbers quoted in the document):
  S   symbolic (sympy): the linearised free-ring equations about steady spin, the dispersion
      relations of in-plane (D5.8) and lateral (D5.9) waves, and the g0 cancellations.
  A   analytic frequency table, m = 0..5, at Omega = 0 and at c = 20 m/s, rotating and fixed
      frames, with the rigid-disc couplings (D5.10-D5.12).
  N   the recommended discrete model (inertial Cartesian nodes, lumped mass, per-link length
      constraints, node-based potential with central differences), linearised numerically
      about steady spin, eigenvalues on the constraint null space, against A; convergence in N
      and the observed order (D5.5, D5.13).
  T   highest frequency of the discrete model (explicit RATTLE stability), step sizes and cost
      estimate at N = 64, 128, 256 (D5.20-D5.22).
  R   a small RATTLE prototype of the nonlinear discrete model (free wheel, no contact): energy
      behaviour and constraint drift over a long run; frequency of a free mode from the run
      (D5.19, validation check 3).
  L   relaxation: the stretched-string step response (distance to 63 %) and the frequency
      response to sinusoidal steer against the first-order lag with sigma + a (D5.25).

Run:  python3 tools/dynamics_check.py [--quick]   (numpy, scipy, sympy)
"""
import sys
import time
import numpy as np
import sympy as sp
from scipy.linalg import null_space, eig

QUICK = "--quick" in sys.argv

# ----------------------------------------------------------------------------------------
# default tyre (docs/derivation.md D1.8) and masses (crates/tyre/presets/passenger.toml)
N0, N1, N2, N3, N12 = -249.05, 19016.0, 3686.7, 10078.0, 671.12   # N m
R_T = 0.3135            # m
RHO = 2.0               # kg/m
M_WHEEL = 20.0          # kg, m of (2.2): the whole wheel in the undeformed state
J2_WHEEL = 0.9          # kg m^2, about the axle
J1_WHEEL = 0.5          # kg m^2, about the vertical
RR3 = RHO * R_T ** 3
M_T = 2 * np.pi * RHO * R_T          # tread mass
J2_T = 2 * np.pi * RHO * R_T ** 3    # tread about the axle
J1_T = np.pi * RHO * R_T ** 3        # tread about a diameter (the vertical)
M_D, J2_D, J1_D = M_WHEEL - M_T, J2_WHEEL - J2_T, J1_WHEEL - J1_T   # disc (D5.2)
C_SPEED = 20.0
OMEGA20 = C_SPEED / R_T

FAILS = []


def check(name, ok, detail=""):
    print(("PASS " if ok else "FAIL ") + name + (("  " + detail) if detail else ""))
    if not ok:
        FAILS.append(name)


def kv(m):
    return (N1 + 2 * N12) * m ** 2 + N2 - N0 * (1 - m ** 2) ** 2


def kw(m):
    return N3 - N0 * m ** 2


# ========================================================================================
# S: symbolic linearisation
# ========================================================================================
def block_S():
    print("\n== S: linearised free-ring equations (sympy) ==")
    t, ph = sp.symbols("t phi", real=True)
    rho, r, Om = sp.symbols("rho r Omega", positive=True)
    n0, n1, n2, n3, n12 = sp.symbols("n0 n1 n2 n3 n12", real=True)
    eps = sp.symbols("epsilon")
    u = sp.Function("u")(ph, t)
    v = sp.Function("v")(ph, t)
    w = sp.Function("w")(ph, t)
    lam = sp.Function("lam")(ph, t)
    ut, vt, wt = u.diff(t), v.diff(t), w.diff(t)
    up, vp, wp = u.diff(ph), v.diff(ph), w.diff(ph)
    # tread kinetic energy per radian (2.2) with X fixed, beta = 0, theta_dot = Omega
    Tk = sp.Rational(1, 2) * rho * r ** 3 * ((ut - Om * v) ** 2 + wt ** 2 + (vt + Om * (1 + u)) ** 2)
    Pi = n0 * u + n1 * u ** 2 / 2 + n2 * v ** 2 / 2 + n3 * w ** 2 / 2 + n12 * up * v
    C = (1 + u + vp) ** 2 + (v - up) ** 2 + wp ** 2 - 1
    L = Tk - Pi + lam * C / 2

    def EL(q):
        return (sp.diff(L, q) - sp.diff(sp.diff(L, q.diff(t)), t)
                - sp.diff(sp.diff(L, q.diff(ph)), ph))

    g0 = rho * r ** 3 * Om ** 2
    lam0 = n0 - g0
    subs_lin = {u: eps * u, v: eps * v, w: eps * w, lam: lam0 + eps * lam}
    eqs = []
    for q in (u, v, w):
        e = EL(q)
        e = e.subs(subs_lin, simultaneous=True).doit()
        e0 = sp.simplify(e.subs(eps, 0))
        e1 = sp.simplify(sp.diff(e, eps).subs(eps, 0))
        eqs.append((e0, e1))
    check("S1 zeroth order: steady spin is an equilibrium with lambda0 = n0 - g0",
          all(sp.simplify(e0) == 0 for e0, _ in eqs))
    # waves exp(i(m phi - w t)); constraint u = -v'
    m, om = sp.symbols("m omega", real=True)
    A, B, Cn, Wm = sp.symbols("A B C W")
    E = sp.exp(sp.I * (m * ph - om * t))
    wave = {u: A * E, v: B * E, lam: Cn * E, w: Wm * E}
    lin = [sp.simplify((e1.subs(wave).doit()) / E) for _, e1 in eqs]
    lin_uv = [sp.expand(x.subs(A, -sp.I * m * B)) for x in lin[:2]]
    sol_C = sp.solve(lin_uv[0], Cn)[0]
    disp = sp.simplify(lin_uv[1].subs(Cn, sol_C) / B)
    rr3 = rho * r ** 3
    kvm = (n1 + 2 * n12) * m ** 2 + n2 - n0 * (1 - m ** 2) ** 2
    target = rr3 * (1 + m ** 2) * om ** 2 + 4 * rr3 * Om * m * om - (kvm + g0 * m ** 2 * (m ** 2 - 3))
    ratio = sp.simplify(disp / target)
    check("S2 in-plane dispersion (D5.8): rho r^3[(1+m^2)w^2 + 4 m Omega w] = kv(m) + g0 m^2(m^2-3)",
          ratio.is_number and ratio != 0, f"ratio = {ratio}")
    dispw = sp.simplify(lin[2] / Wm)
    targw = rr3 * om ** 2 - ((n3 - n0 * m ** 2) + g0 * m ** 2)
    rw = sp.simplify(dispw / targw)
    check("S3 lateral dispersion (D5.9): rho r^3 w^2 = kw(m) + g0 m^2 (no Coriolis)",
          rw.is_number and rw != 0, f"ratio = {rw}")
    # discriminant identity
    disc = sp.expand(4 * Om ** 2 * m ** 2 + (1 + m ** 2) * Om ** 2 * m ** 2 * (m ** 2 - 3))
    check("S4 4m^2 + (1+m^2) m^2 (m^2-3) = m^2 (m^2-1)^2",
          sp.simplify(disc - Om ** 2 * m ** 2 * (m ** 2 - 1) ** 2) == 0)
    # steady travelling fields U(phi + Omega t): every g0 term cancels (D3.6)
    al = sp.symbols("alpha")
    Uf, Vf, Wf = sp.Function("U"), sp.Function("V"), sp.Function("W")
    nu = sp.Function("nu")
    st = {u: Uf(ph + Om * t), v: Vf(ph + Om * t), w: Wf(ph + Om * t), lam: nu(ph + Om * t)}
    ok = True
    for _, e1 in eqs:
        ee = sp.expand(e1.subs(st).doit())
        ee = ee.subs(ph, al - Om * t)
        coeff_g = sp.simplify(sp.expand(ee).coeff(rho))
        ok &= sp.simplify(coeff_g) == 0
    check("S5 steady travelling fields: the linear equations contain no rho (g0 cancels)", ok)


# ========================================================================================
# A: analytic frequencies
# ========================================================================================
def lateral_m1_yaw(Om):
    """Lateral m = 1 with the disc free in yaw (beta), camber locked (D5.12): fixed frame.
    Coordinates (beta, psi = ring yaw, b = ring tilt about x1); returns positive omegas."""
    I = J1_T
    K = np.pi * kw(1)
    G = 2 * I * Om
    # det [[J1d s^2 + K, -K, 0], [-K, I s^2 + K, G s], [0, -G s, I s^2 + K]] = 0, s = i w
    s = np.poly1d([1, 0])
    a11 = J1_D * s * s + K
    a22 = I * s * s + K
    a23 = G * s
    det = a11 * (a22 * a22 + a23 * a23) - K * K * a22
    rts = det.roots
    w = np.sort(np.abs(rts.imag[rts.imag > 1e-9]))
    return w


def analytic_table(Om, disc=True):
    """Rows (family, m_signed, omega_rot, omega_fixed) in rad/s; disc coupling for m = 0, 1."""
    rows = []
    g0 = RR3 * Om ** 2
    for m in range(0, 6):
        for sgn in ([1] if m == 0 else [1, -1]):
            ms = sgn * m
            if m == 0:
                if disc:
                    wr = np.sqrt(2 * np.pi * (N2 - N0) * (1 / J2_T + 1 / J2_D))
                else:
                    wr = np.sqrt((N2 - N0) / RR3)
                rows.append(("in-plane", 0, wr, wr))
                continue
            if m == 1:
                k = np.pi * kv(1) / R_T ** 2
                wf = np.sqrt(k * (1 / M_T + (1 / M_D if disc else 0.0)))
                # e^{i(m phi - w t)}, fixed-frame w_f = w_rot + m Omega
                wr = wf - ms * Om
                rows.append(("in-plane", ms, wr, wf))
                continue
            disc_ = (1 + m * m) * kv(m) / RR3 + Om ** 2 * m * m * (m * m - 1) ** 2
            wr = (-2 * ms * Om + np.sqrt(disc_)) / (1 + m * m)
            rows.append(("in-plane", ms, wr, wr + ms * Om))
    for m in range(0, 6):
        for sgn in ([1] if m == 0 else [1, -1]):
            ms = sgn * m
            if m == 0:
                k = 2 * np.pi * N3 / R_T ** 2
                wr = np.sqrt(k * (1 / M_T + (1 / M_D if disc else 0.0)))
                rows.append(("lateral", 0, wr, wr))
                continue
            wr = np.sqrt(kw(m) / RR3 + m * m * Om ** 2)
            rows.append(("lateral", ms, wr, wr + ms * Om))
    _ = g0
    return rows


def block_A():
    print("\n== A: analytic free-ring frequencies (default tyre) ==")
    print(f"tread mass {M_T:.4f} kg, J2_tread {J2_T:.5f}, J1_tread {J1_T:.5f} kg m^2; "
          f"disc m_d {M_D:.4f} kg, J2d {J2_D:.5f}, J1d {J1_D:.5f} kg m^2; rho r^3 = {RR3:.6f}")
    print(f"Omega(20 m/s) = {OMEGA20:.4f} rad/s, g0 = {RR3 * OMEGA20 ** 2:.3f} N m")
    for Om, lab in ((0.0, "Omega = 0"), (OMEGA20, "c = 20 m/s")):
        print(f"\n-- {lab}: disc coupled for m = 0, 1 (rad/s and Hz); "
              "mode exp(i(m phi - w t)) in the disc frame; fixed frame w_f = w + m Omega --")
        print(f"{'family':9s} {'m':>3s} {'w_rot':>10s} {'f_rot Hz':>9s} {'w_fixed':>10s} "
              f"{'f_fix Hz':>9s} | disc locked: {'w_rot':>9s}")
        rows = analytic_table(Om, True)
        rows_l = analytic_table(Om, False)
        for (fam, ms, wr, wf), (_, _, wrl, _) in zip(rows, rows_l):
            if Om == 0 and ms < 0:
                continue
            print(f"{fam:9s} {ms:3d} {wr:10.3f} {wr / 2 / np.pi:9.3f} {wf:10.3f} "
                  f"{wf / 2 / np.pi:9.3f} | {wrl:9.3f}")
        wy = lateral_m1_yaw(Om)
        print(f"lateral m = 1 with the disc free in yaw (fixed frame), rad/s: "
              + ", ".join(f"{x:.3f}" for x in wy) + "  Hz: " + ", ".join(f"{x / 2 / np.pi:.3f}" for x in wy))
    # checks on limits
    w0 = lateral_m1_yaw(0.0)
    ok = (abs(w0[0] - np.sqrt(kw(1) / RR3)) < 1e-6 * w0[0]
          and abs(w0[1] - np.sqrt(np.pi * kw(1) * (1 / J1_T + 1 / J1_D))) < 1e-6 * w0[1])
    check("A1 lateral m=1, Omega=0: tilt sqrt(kw(1)/rho r^3), yaw sqrt(pi kw(1)(1/J1t + 1/J1d))", ok)
    # J1_D -> infinity limit reproduces the ring-only fixed-frame pair |Omega -+ sqrt(Om^2 + K/I)|
    Om = OMEGA20
    I = J1_T
    K = np.pi * kw(1)
    big = lateral_m1_yaw.__globals__["J1_D"]
    globals()["J1_D"] = 1e12
    wl = lateral_m1_yaw(Om)
    globals()["J1_D"] = big
    ring = sorted([abs(-Om + np.sqrt(Om ** 2 + K / I)), abs(Om + np.sqrt(Om ** 2 + K / I))])
    check("A2 lateral m=1, yaw locked: fixed-frame sqrt(Om^2 + kw/rho r^3) -+ Omega",
          np.allclose(sorted(wl)[-2:], ring, rtol=1e-6), f"{sorted(wl)[-2:]} vs {ring}")


# ========================================================================================
# N: discrete model, linearised
# ========================================================================================
def ex(ph):
    return np.stack([np.cos(ph), np.zeros_like(ph), -np.sin(ph)], -1)


def ez(ph):
    return np.stack([np.sin(ph), np.zeros_like(ph), np.cos(ph)], -1)


EY = np.array([0.0, 1.0, 0.0])
L3 = np.array([0.0, 0.0, 1.0])   # inertial vertical in the disc frame at theta = 0


def cross_mat(a):
    return np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])


def discrete_linear(Nn, Om, disc=True, yaw=False):
    """Linearised discrete model in the frame rotating at Om about e_y.
    DOFs: p_j (3N, node positions), then xi (3, disc centre) and vartheta (spin) if disc,
    then beta (yaw about the vertical) if yaw (only time-invariant at Om = 0).
    Returns M, G, K, J (constraint Jacobian), index info."""
    h = 2 * np.pi / Nn
    ph = h * np.arange(Nn)
    y0 = R_T * ex(ph)
    mj = RHO * R_T * h
    nd = 3 * Nn + (4 if disc else 0) + (1 if yaw else 0)
    M = np.zeros((nd, nd))
    G = np.zeros((nd, nd))
    K = np.zeros((nd, nd))
    Omv = Om * EY
    Wx = cross_mat(Omv)
    for j in range(Nn):
        s = slice(3 * j, 3 * j + 3)
        M[s, s] = mj * np.eye(3)
        G[s, s] = 2 * mj * Wx
        K[s, s] += -mj * (Om ** 2 * np.eye(3) - np.outer(Omv, Omv))
    ixi = 3 * Nn
    ith = 3 * Nn + 3
    ib = nd - 1
    if disc:
        M[ixi:ixi + 3, ixi:ixi + 3] = M_D * np.eye(3)
        G[ixi:ixi + 3, ixi:ixi + 3] = 2 * M_D * Wx
        K[ixi:ixi + 3, ixi:ixi + 3] += -M_D * (Om ** 2 * np.eye(3) - np.outer(Omv, Omv))
        M[ith, ith] = J2_D
    if yaw:
        M[ib, ib] = J1_D
    # map q -> relative displacement dy (3N) at first order: dy_j = dp_j - xi - omega x y0_j
    Tm = np.zeros((3 * Nn, nd))
    for j in range(Nn):
        Tm[3 * j:3 * j + 3, 3 * j:3 * j + 3] = np.eye(3)
        if disc:
            Tm[3 * j:3 * j + 3, ixi:ixi + 3] = -np.eye(3)
            Tm[3 * j:3 * j + 3, ith] = -np.cross(EY, y0[j])
        if yaw:
            Tm[3 * j:3 * j + 3, ib] = -np.cross(L3, y0[j])
    # (u, v, w) from dy
    Ruvw = np.zeros((3 * Nn, 3 * Nn))
    exj, ezj = ex(ph), ez(ph)
    for j in range(Nn):
        Ruvw[j, 3 * j:3 * j + 3] = exj[j] / R_T
        Ruvw[Nn + j, 3 * j:3 * j + 3] = -ezj[j] / R_T
        Ruvw[2 * Nn + j, 3 * j:3 * j + 3] = EY / R_T
    D = (np.roll(np.eye(Nn), 1, axis=1) - np.roll(np.eye(Nn), -1, axis=1)) / (2 * h)
    Hs = np.zeros((3 * Nn, 3 * Nn))
    Hs[:Nn, :Nn] = N1 * h * np.eye(Nn)
    Hs[Nn:2 * Nn, Nn:2 * Nn] = N2 * h * np.eye(Nn)
    Hs[2 * Nn:, 2 * Nn:] = N3 * h * np.eye(Nn)
    Hs[:Nn, Nn:2 * Nn] = N12 * h * D.T
    Hs[Nn:2 * Nn, :Nn] = N12 * h * D
    A = Ruvw.T @ Hs @ Ruvw
    K += Tm.T @ A @ Tm
    # second-order part of the relative displacement times the preload gradient g_j
    g = (N0 * h / R_T) * exj        # dV/dy_j at the reference
    rots = []
    if disc:
        rots.append((ith, EY))
    if yaw:
        rots.append((ib, L3))
    for ia, a in rots:
        for ib_, b in rots:
            # 1/2 [omega]x^2 y0: d2/(da db) of g . (1/2 (w x (w x y0))) summed
            val = 0.0
            for j in range(Nn):
                val += 0.5 * g[j] @ (np.cross(a, np.cross(b, y0[j])) + np.cross(b, np.cross(a, y0[j])))
            K[ia, ib_] += val
        # bilinear - g . (omega x (dp - xi))
        for j in range(Nn):
            c = -np.cross(g[j], a) * -1.0   # d/d(dp) of -g.(a x d) = -(g x a)... see below
            # -g.(a x d) = -d.(g x a)  ->  gradient wrt d: -(g x a)
            c = -np.cross(g[j], a)
            K[ia, 3 * j:3 * j + 3] += c
            K[3 * j:3 * j + 3, ia] += c
            if disc:
                K[ia, ixi:ixi + 3] -= c
                K[ixi:ixi + 3, ia] -= c
    # constraints c_k = |p_{k+1} - p_k|^2 - l0^2 and the equilibrium multipliers
    J = np.zeros((Nn, nd))
    for k in range(Nn):
        kp = (k + 1) % Nn
        d = y0[kp] - y0[k]
        J[k, 3 * kp:3 * kp + 3] = 2 * d
        J[k, 3 * k:3 * k + 3] = -2 * d
    # equilibrium: grad V - grad T_cf + J^T mu0 = 0 on the node DOFs
    gradV = np.zeros(nd)
    gradV[:3 * Nn] = g.reshape(-1)
    gradT = np.zeros(nd)
    gradT[:3 * Nn] = (mj * Om ** 2 * y0).reshape(-1)
    rhs = -(gradV - gradT)
    mu0, *_ = np.linalg.lstsq(J.T, rhs, rcond=None)
    res = np.linalg.norm(J.T @ mu0 - rhs) / np.linalg.norm(rhs)
    for k in range(Nn):
        kp = (k + 1) % Nn
        for (a, b, sg) in ((k, k, 1), (kp, kp, 1), (k, kp, -1), (kp, k, -1)):
            K[3 * a:3 * a + 3, 3 * b:3 * b + 3] += 2 * mu0[k] * sg * np.eye(3)
    info = dict(Nn=Nn, h=h, ph=ph, y0=y0, Tm=Tm, ixi=ixi, ith=ith, mu0=mu0, res=res, mj=mj)
    return M, G, K, J, info


def reduced(M, G, K, J):
    Z = null_space(J)
    return Z, Z.T @ M @ Z, Z.T @ G @ Z, Z.T @ K @ Z


def modes(Nn, Om, disc=True, yaw=False):
    M, G, K, J, info = discrete_linear(Nn, Om, disc, yaw)
    Z, Mr, Gr, Kr = reduced(M, G, K, J)
    n = Mr.shape[0]
    Minv = np.linalg.inv(Mr)
    Aa = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ Kr, -Minv @ Gr]])
    lam, vec = eig(Aa)
    out = []
    Nn_ = info["Nn"]
    ph = info["ph"]
    for i in range(len(lam)):
        wnum = lam[i].imag
        if wnum <= 1e-6:
            continue
        q = Z @ vec[:n, i]
        dy = (info["Tm"] @ q).reshape(Nn_, 3)
        vv = -np.einsum("ij,ij->i", dy, ez(ph)) / R_T
        ww = dy[:, 1] / R_T
        eip = np.linalg.norm(vv) + np.linalg.norm(np.einsum("ij,ij->i", dy, ex(ph)))
        fam = "lateral" if np.linalg.norm(ww) > eip else "in-plane"
        f = np.fft.fft(ww if fam == "lateral" else vv)
        k = int(np.argmax(np.abs(f)))
        mnum = k if k <= Nn_ // 2 else k - Nn_
        # x e^{i w t} with x ~ e^{i mnum phi}  ==  conj: e^{i(m phi - w t)} with m = -mnum
        out.append((fam, -mnum, wnum))
    return out, info, lam


def match(discrete, fam, ms, w_target, Om):
    # lateral waves are degenerate in +-m in the rotating frame (no Coriolis), and every family
    # is degenerate at Omega = 0: the eigenvectors mix e^{+-im phi}, so match on |m| and on
    # the nearest frequency
    cands = [w for (f, m, w) in discrete if f == fam and abs(m) == abs(ms)]
    if not cands:
        return np.nan
    cands = np.array(cands)
    return cands[np.argmin(np.abs(cands - w_target))]


def block_N():
    print("\n== N: discrete model (Cartesian nodes, lumped mass, link constraints), "
          "linearised eigenvalues ==")
    Ns = [16, 32, 64] if QUICK else [16, 32, 64, 128]
    results = {}
    for Om, lab in ((0.0, "Omega=0"), (OMEGA20, "20 m/s")):
        tab = analytic_table(Om, True)
        errs = {}
        for Nn in Ns:
            disc_modes, info, _ = modes(Nn, Om, disc=True, yaw=False)
            assert info["res"] < 1e-10
            for fam, ms, wr, wf in tab:
                if Om == 0 and ms < 0:
                    continue
                wd = match(disc_modes, fam, ms, wr, Om)
                errs.setdefault((fam, ms), []).append((wd - wr) / wr)
        results[lab] = errs
        print(f"\n-- {lab}: relative error of the discrete frequency (disc free in X, theta; "
              f"yaw locked), N = {Ns} --")
        for (fam, ms), e in errs.items():
            e = np.array(e)
            orders = np.log2(np.abs(e[:-1] / e[1:]))
            print(f"{fam:9s} m={ms:3d} " + " ".join(f"{x: .3e}" for x in e)
                  + "   order " + " ".join(f"{o:.2f}" for o in orders))
        worst_last = max(abs(e[-1]) for e in errs.values())
        tol = 5e-3 if Ns[-1] >= 128 else 1e-2
        check(f"N1 {lab}: all m <= 5 within {tol * 100:.1f} % at N = {Ns[-1]}", worst_last < tol,
              f"worst {worst_last:.2e}")
        # order: m >= 2 modes, last two N
        ords = [np.log2(abs(e[-2] / e[-1])) for (f, m), e in errs.items()
                if abs(m) >= 2 and abs(e[-1]) > 1e-12]
        check(f"N2 {lab}: observed order ~2 (m >= 2, last halving)",
              min(ords) > 1.8 and max(ords) < 2.2, f"orders {min(ords):.2f}..{max(ords):.2f}")
    # yaw-coupled lateral m = 1 at Omega = 0
    Nn = 64
    disc_modes, info, lam = modes(Nn, 0.0, disc=True, yaw=True)
    wy = lateral_m1_yaw(0.0)
    got = [match(disc_modes, "lateral", 1, w, 0.0) for w in wy]
    rel = [abs(g - w) / w for g, w in zip(got, wy)]
    check("N3 Omega=0, disc free in yaw: lateral m=1 tilt and yaw modes (N=64)", max(rel) < 2e-3,
          f"{got} vs {list(wy)}")
    nzero = np.sum(np.abs(lam) < 1e-3)
    check("N4 free wheel with yaw: 5 rigid-body modes (X1, X2, X3, theta, beta) -> 10 zero "
          "eigenvalues of the first-order system", nzero == 10, f"{nzero}")
    # dispersion at the fast in-plane spatial scale: m ~ D3 ~ 9 (static stiffness)
    print("\n-- static stiffness error at wave number m ~ D3 = 8.92 (boundary-layer scale), "
          "Omega = 0, disc locked --")
    for Nn in [32, 64, 128, 256] if not QUICK else [32, 64, 128]:
        dm, info, _ = modes(Nn, 0.0, disc=False)
        row = []
        for m in (9,):
            wa = np.sqrt(kv(m) / (RR3 * (1 + m * m)))
            wd = match(dm, "in-plane", m, wa, 0.0)
            row.append((wd ** 2 - wa ** 2) / wa ** 2)
            wl = np.sqrt(kw(m) / RR3)
            wdl = match(dm, "lateral", m, wl, 0.0)
            row.append((wdl ** 2 - wl ** 2) / wl ** 2)
        print(f"N = {Nn:4d}: in-plane kappa error {row[0]: .3e}, lateral {row[1]: .3e}  "
              f"(h D3 = {2 * np.pi / Nn * 8.9188:.3f})")
    # discrete lateral decay rate gamma_h of the static free arc (links carry the preload
    # tension 2 mu0 |l|, nodes the foundation n3 h):  n3 h = 8 mu0 r^2 sinh^2(gamma_h h / 2)
    print("\n-- discrete lateral relaxation length and cornering stiffness (string form "
          "2 c_y (sigma + a)^2), static --")
    gam = np.sqrt(-N3 / N0)
    cy = N3 / R_T ** 3
    for Nn in (32, 64, 128, 256):
        _, _, _, _, info = discrete_linear(Nn, 0.0, disc=False)
        mu0 = info["mu0"][0]
        h = 2 * np.pi / Nn
        gh = (2 / h) * np.arcsinh(np.sqrt(N3 * h / (8 * mu0 * R_T ** 2)))
        sig, sigh = R_T / gam, R_T / gh
        line = f"N = {Nn:4d}: mu0 = {mu0:.4e}, gamma_h = {gh:.5f} (gamma {gam:.5f}), sigma_h/sigma - 1 = {sigh / sig - 1: .3e}"
        for a in (R_T * 0.096692, R_T * 0.354881):
            line += f"; C_Fa err (a = {a * 1e3:.0f} mm) {((sigh + a) / (sig + a)) ** 2 - 1: .2e}"
        # Numerov-weighted foundation n3 h (w_{j-1} + 10 w_j + w_{j+1})/12 (option, D5.6):
        # n3 h (10 + 2 cosh x)/12 = 4 mu0 r^2 (cosh x - 1),  x = gamma_h h
        cx = (10 * N3 * h / 12 + 4 * mu0 * R_T ** 2) / (4 * mu0 * R_T ** 2 - 2 * N3 * h / 12)
        ghn = np.arccosh(cx) / h
        line += f"; Numerov: sigma_h/sigma - 1 = {gam / ghn - 1: .2e}"
        print(line)
    return results


# ========================================================================================
# T: step size and cost
# ========================================================================================
def block_T():
    print("\n== T: highest frequency (explicit RATTLE limit), step sizes, cost ==")
    Ns = [32, 64, 128] if QUICK else [32, 64, 128, 256]
    out = {}
    for Nn in Ns:
        row = []
        for Om in (0.0, OMEGA20):
            # Verlet stability is governed by the stiffness of the potential plus the geometric
            # stiffness of the constraints (tension T0 + rho c^2), in the inertial frame: drop
            # the centrifugal and Coriolis terms of the rotating frame.
            M, G, K, J, info = discrete_linear(Nn, Om, disc=True, yaw=True)
            mj = info["mj"]
            for j in range(Nn):
                s = slice(3 * j, 3 * j + 3)
                K[s, s] -= -mj * (Om ** 2 * np.eye(3) - np.outer(Om * EY, Om * EY))
            K[info["ixi"]:info["ixi"] + 3, info["ixi"]:info["ixi"] + 3] -= \
                -M_D * (Om ** 2 * np.eye(3) - np.outer(Om * EY, Om * EY))
            Z, Mr, Gr, Kr = reduced(M, 0 * G, K, J)
            ev = np.linalg.eigvalsh(np.linalg.solve(np.linalg.cholesky(Mr), np.linalg.solve(
                np.linalg.cholesky(Mr), Kr).T))
            row.append(np.sqrt(ev.max()))
        out[Nn] = row
        dts = [2 / w for w in row]
        print(f"N = {Nn:4d}: w_max = {row[0]:8.1f} rad/s (rest), {row[1]:8.1f} rad/s (20 m/s); "
              f"dt_stab = 2/w_max = {dts[0] * 1e3:.3f} ms, {dts[1] * 1e3:.3f} ms; node passage "
              f"h/Omega = {2 * np.pi / Nn / OMEGA20 * 1e3:.3f} ms")
    # scaling of w_max with N: ~ N (CFL) -> cost per simulated second ~ N^2
    Nl = sorted(out)
    ratio = out[Nl[-1]][1] / out[Nl[-2]][1]
    check("T1 w_max doubles with N (wave-speed CFL: w_max ~ 2 sqrt(T/rho) / (r h))",
          1.9 < ratio < 2.1, f"ratio {ratio:.3f}")
    # predicted: 2 sqrt((T0 + rho c^2)/rho)/(r h)
    for Nn in Nl:
        h = 2 * np.pi / Nn
        pred = 2 * np.sqrt((-N0 / R_T + RHO * C_SPEED ** 2) / RHO) / (R_T * h)
        print(f"   N = {Nn}: string estimate 2 sqrt((T0 + rho c^2)/rho)/(r h) = {pred:.1f} rad/s "
              f"(measured {out[Nn][1]:.1f})")
    # cost model
    print("\n   cost model: RATTLE step = 1 force evaluation + k Newton iterations on the cyclic "
          "tridiagonal link system")
    fl_force, fl_newton, kit = 120, 40, 3
    for Nn in Nl:
        w = out[Nn][1]
        dt = 0.8 * 2 / w
        flops = Nn * (fl_force + kit * fl_newton + 30)
        steps = 1 / dt
        for gf in (0.5, 1.0):
            rtf = gf * 1e9 / (flops * steps)
            print(f"   N = {Nn:4d}: dt = {dt * 1e3:.3f} ms, {steps:8.0f} steps/s simulated, "
                  f"{flops:7d} flop/step, at {gf} Gflop/s sustained: real-time factor {rtf:6.1f}")
    return out


# ========================================================================================
# R: RATTLE prototype of the nonlinear discrete model, no contact
# ========================================================================================
def rot2(t):
    c, s = np.cos(t), np.sin(t)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rot3(b):
    c, s = np.cos(b), np.sin(b)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


class Ring:
    """Nonlinear discrete model: q = (R_j (N x 3, inertial), X (3), beta, theta)."""

    def __init__(self, Nn):
        self.N = Nn
        self.h = 2 * np.pi / Nn
        self.ph = self.h * np.arange(Nn)
        self.exj, self.ezj = ex(self.ph), ez(self.ph)
        self.mj = RHO * R_T * self.h
        self.l0sq = (2 * R_T * np.sin(self.h / 2)) ** 2
        self.minv = np.concatenate([np.full(3 * Nn, 1 / self.mj), np.full(3, 1 / M_D),
                                    [1 / J1_D, 1 / J2_D]])

    def split(self, q):
        Nn = self.N
        return q[:3 * Nn].reshape(Nn, 3), q[3 * Nn:3 * Nn + 3], q[-2], q[-1]

    def uvw(self, q):
        Rn, X, b, th = self.split(q)
        Q = rot3(b) @ rot2(th)
        y = (Rn - X) @ Q          # rows: Q^T (R - X)
        u = np.einsum("ij,ij->i", y, self.exj) / R_T - 1
        v = -np.einsum("ij,ij->i", y, self.ezj) / R_T
        w = y[:, 1] / R_T
        return y, u, v, w, Q

    def potential_grad(self, q):
        h = self.h
        y, u, v, w, Q = self.uvw(q)
        Du = (np.roll(u, -1) - np.roll(u, 1)) / (2 * h)
        Dv = (np.roll(v, -1) - np.roll(v, 1)) / (2 * h)
        V = h * np.sum(N0 * u + 0.5 * N1 * u * u + 0.5 * N2 * v * v + 0.5 * N3 * w * w + N12 * Du * v)
        # d/du, d/dv, d/dw (D skew: sum (Du) v -> d/du = -Dv... : d/du_j sum_k (Du)_k v_k = (D^T v)_j = -(Dv)_j)
        Vu = h * (N0 + N1 * u - N12 * Dv)
        Vv = h * (N2 * v + N12 * Du)
        Vw = h * (N3 * w)
        gy = (Vu[:, None] * self.exj - Vv[:, None] * self.ezj + Vw[:, None] * EY) / R_T
        Rn, X, b, th = self.split(q)
        gR = gy @ Q.T             # dV/dR = Q gy
        gX = -gR.sum(0)
        # theta: y = Q2(th)^T Q3(b)^T (R - X); dy/dth = -[e2]x y ; dV/dth = sum gy . (-(e2 x y))
        gth = -np.sum(np.einsum("ij,ij->i", gy, np.cross(EY, y)))
        # beta: dy/db = Q2^T (-(l3 x Q3^T (R - X))) = -(Q2^T l3) x y
        l3d = rot2(th).T @ L3
        gb = -np.sum(np.einsum("ij,ij->i", gy, np.cross(l3d, y)))
        return V, np.concatenate([gR.reshape(-1), gX, [gb, gth]])

    def cons(self, q):
        Rn = q[:3 * self.N].reshape(self.N, 3)
        d = np.roll(Rn, -1, 0) - Rn
        return np.sum(d * d, 1) - self.l0sq, d

    def JT(self, d, mu):
        """J^T mu for c_k = |R_{k+1} - R_k|^2 - l0^2 (node part only)."""
        f = 2 * mu[:, None] * d
        g = -f + np.roll(f, 1, 0)
        out = np.zeros(3 * self.N + 5)
        out[:3 * self.N] = g.reshape(-1)
        return out

    def project_pos(self, qt, d_old, tol=1e-14):
        """Find mu with c(qt - M^-1 J(q_old)^T mu) = 0 (SHAKE by Newton, cyclic tridiagonal)."""
        Nn = self.N
        mu = np.zeros(Nn)
        q = qt.copy()
        for it in range(20):
            c, d = self.cons(q)
            if np.max(np.abs(c)) < tol * self.l0sq:
                return q, it
            # Jacobian dc_k/dmu_i = -(J(q) M^-1 J(q_old)^T)_{ki}: tridiagonal cyclic
            A = np.zeros((Nn, Nn))
            im = 1 / self.mj
            for k in range(Nn):
                A[k, k] = -2 * d[k] @ (2 * im * 2 * d_old[k])
                A[k, (k + 1) % Nn] += -2 * d[k] @ (-2 * im * d_old[(k + 1) % Nn]) * 1.0
                A[k, (k - 1) % Nn] += -2 * d[k] @ (-2 * im * d_old[(k - 1) % Nn]) * 1.0
            dmu = np.linalg.solve(A, -c)
            mu += dmu
            q = qt - self.minv * self.JT(d_old, mu)
        return q, 99

    def project_vel(self, q, p):
        c, d = self.cons(q)
        Nn = self.N
        im = 1 / self.mj
        A = np.zeros((Nn, Nn))
        for k in range(Nn):
            A[k, k] = 2 * d[k] @ (2 * im * 2 * d[k])
            A[k, (k + 1) % Nn] = 2 * d[k] @ (-2 * im * d[(k + 1) % Nn])
            A[k, (k - 1) % Nn] = 2 * d[k] @ (-2 * im * d[(k - 1) % Nn])
        vel = self.minv * p
        Rd = vel[:3 * Nn].reshape(Nn, 3)
        cd = 2 * np.sum(d * (np.roll(Rd, -1, 0) - Rd), 1)
        mu = np.linalg.solve(A, cd)
        return p - self.JT(d, mu)

    def energy(self, q, p):
        V, _ = self.potential_grad(q)
        return 0.5 * np.sum(self.minv * p * p) + V


def block_R():
    print("\n== R: RATTLE prototype (nonlinear discrete model, free wheel, no contact) ==")
    Nn = 32
    ring = Ring(Nn)
    # initial state: steady spin at 20 m/s plus a small in-plane m = 3 and lateral m = 2 perturbation
    Om = OMEGA20
    ph = ring.ph
    amp = 2e-3
    vv = amp * np.cos(3 * ph)
    uu = -(-3 * amp * np.sin(3 * ph))     # u = -v'
    ww = amp * np.cos(2 * ph)
    y = (R_T * ((1 + uu)[:, None] * ring.exj - vv[:, None] * ring.ezj + ww[:, None] * EY))
    # scale each link to the exact length: project positions first
    q = np.concatenate([y.reshape(-1), np.zeros(3), [0.0, 0.0]])
    _, d0 = ring.cons(q)
    q, _ = ring.project_pos(q, d0)
    # velocities: rigid spin of tread and disc (inertial): Rdot = Om e_y x R
    Rn, X, b, th = ring.split(q)
    Rd = np.cross(Om * EY, Rn)
    p = np.concatenate([(ring.mj * Rd).reshape(-1), np.zeros(3), [0.0, J2_D * Om]])
    p = ring.project_vel(q, p)
    dt = 2e-5
    T_end = 0.1 if QUICK else 0.4
    nsteps = int(T_end / dt)
    E0 = ring.energy(q, p)
    _, g = ring.potential_grad(q)
    Es, cmax, ts, wsig = [], 0.0, [], []
    t0 = time.time()
    for n in range(nsteps):
        # RATTLE: kick, drift, position projection, kick, velocity projection
        ph_ = p - 0.5 * dt * g
        _, dold = ring.cons(q)
        qt = q + dt * ring.minv * ph_
        qn, it = ring.project_pos(qt, dold)
        ph_ = ph_ + (qn - qt) / (dt * ring.minv)
        q = qn
        _, g = ring.potential_grad(q)
        p = ph_ - 0.5 * dt * g
        p = ring.project_vel(q, p)
        if n % 10 == 0:
            Es.append(ring.energy(q, p))
            c, _ = ring.cons(q)
            cmax = max(cmax, np.max(np.abs(c)) / ring.l0sq)
            yq, u, v, w, Q = ring.uvw(q)
            ts.append(n * dt)
            wsig.append(np.sum(w * np.cos(2 * ph)) * 2 / Nn)
    wall = time.time() - t0
    Es = np.array(Es)
    rel = np.max(np.abs(Es - E0)) / abs(E0)
    print(f"N = {Nn}, dt = {dt:.1e} s, {nsteps} steps, {T_end} s simulated ({wall:.1f} s wall, "
          f"python); E0 = {E0:.6f} J; max |E - E0|/|E0| = {rel:.2e}; max |c|/l0^2 = {cmax:.1e}")
    # energy error should be O(dt^2) and bounded (no drift): compare halves
    drift = abs(np.mean(Es[len(Es) // 2:]) - np.mean(Es[:len(Es) // 2])) / abs(E0)
    check("R1 energy error bounded, no drift (|E-E0|/E0 < 1e-6)", rel < 1e-6, f"{rel:.2e}, drift {drift:.1e}")
    check("R2 constraints held to round-off", cmax < 1e-11, f"{cmax:.1e}")
    # frequency of the lateral m = 2 component in the disc frame (spectrum peak)
    ts = np.array(ts)
    sig = np.array(wsig) - np.mean(wsig)
    nfft = 1 << 18
    F = np.abs(np.fft.rfft(sig * np.hanning(len(sig)), nfft))
    fr = np.fft.rfftfreq(nfft, ts[1] - ts[0]) * 2 * np.pi
    wpk = fr[np.argmax(F)]
    # discrete-model prediction (linear, N = 32, rotating frame) and continuum
    dm, _, _ = modes(Nn, Om, disc=True)
    wc = np.sqrt(kw(2) / RR3 + 4 * Om ** 2)
    wd = match(dm, "lateral", 2, wc, Om)
    check("R3 lateral m=2 frequency from the nonlinear RATTLE run = linearised discrete model "
          "(rotating frame)", abs(wpk - wd) / wd < 2e-2 * (0.4 / T_end),
          f"run {wpk:.2f}, linear discrete {wd:.2f}, continuum {wc:.2f} rad/s")


# ========================================================================================
# L: relaxation and sinusoidal steer (stretched string, the reference of validation check 4)
# ========================================================================================
def string_step(a, sig, smax, ns=4000):
    """Step in slip angle (unit) at s = 0 for the stretched string; returns s, F/F_inf."""
    s = np.linspace(0, smax, ns)
    F = []
    for si in s:
        v1 = sig + (-a - sig) * np.exp(-si / sig)
        x = np.linspace(-a, a, 801)
        s0 = si - (a - x)
        laid = s0 > 0
        v1s0 = sig + (-a - sig) * np.exp(-np.clip(s0, 0, None) / sig)
        v = np.where(laid, v1s0 + (a - x), -x)
        v2 = v[0]
        F.append(np.trapezoid(v, x) + sig * (v1 + v2))
    F = np.array(F) / (2 * (sig + a) ** 2)
    return s, F


def string_freq(a, sig, k):
    """Yaw oscillation psi = e^{i k s} (k = omega / c, path wave number); F/psi normalised."""
    V1 = sig * (1 - 1j * k * a) / (1 + 1j * k * sig)
    x = np.linspace(-a, a, 2001)
    v = (V1 + a) * np.exp(-1j * k * (a - x)) - x
    v2 = v[0]
    F = np.trapezoid(v, x) + sig * (V1 + v2)
    return F / (2 * (sig + a) ** 2)


def block_L():
    print("\n== L: relaxation (stretched string = steady ring model, D3.12) ==")
    sig = R_T / np.sqrt(-N3 / N0)
    cy = N3 / R_T ** 3
    for P, a in ((300.0, R_T * 0.096692), (3000.0, R_T * 0.354881)):
        s, F = string_step(a, sig, 8 * (sig + a))
        s63 = np.interp(0.632, F, s)
        CFa = 2 * cy * (sig + a) ** 2
        CFy = 2 * cy * (sig + a)
        print(f"P = {P:6.0f} N: a = {a * 1e3:.2f} mm, sigma = {sig * 1e3:.3f} mm, "
              f"C_Fa = {CFa:.1f} N/rad, C_Fy = {CFy:.0f} N/m, sigma_F = C_Fa/C_Fy = sigma + a = "
              f"{(sig + a) * 1e3:.2f} mm; string step: s(63 %) = {s63 * 1e3:.2f} mm "
              f"(ratio to sigma + a: {s63 / (sig + a):.3f})")
        print("    sinusoidal steer, |F2/eps| / C_Fa and phase (deg): string vs first-order lag "
              "1/(1 + i k (sigma + a)), k = omega/c")
        for lam_path in (4.0, 2.0, 1.0, 0.5, 0.25):
            k = 2 * np.pi / lam_path
            Fs = string_freq(a, sig, k)
            F1 = 1 / (1 + 1j * k * (sig + a))
            print(f"    path wavelength {lam_path:5.2f} m (f = {C_SPEED / lam_path:5.1f} Hz at 20 m/s): "
                  f"string {abs(Fs):.4f} {np.degrees(np.angle(Fs)):7.2f} | lag {abs(F1):.4f} "
                  f"{np.degrees(np.angle(F1)):7.2f}")
        Fs0 = string_freq(a, sig, 1e-6)
        check(f"L1 P={P:.0f}: string frequency response -> 1 as k -> 0", abs(Fs0 - 1) < 1e-5)
        check(f"L2 P={P:.0f}: step response starts at 0 and tends to 1",
              abs(F[0]) < 1e-9 and abs(F[-1] - 1) < 1e-3, f"{F[0]:.1e}, {F[-1]:.4f}")


def main():
    block_S()
    block_A()
    block_N()
    block_T()
    block_R()
    block_L()
    print()
    if FAILS:
        print("FAILED: " + ", ".join(FAILS))
        sys.exit(1)
    print("all checks passed")


if __name__ == "__main__":
    main()
