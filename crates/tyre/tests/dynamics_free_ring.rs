//! The free ring of the time-domain model (issue 4, checks 2 and 3; docs/derivation-dynamics.md
//! D5.1–D5.13, D5.18).
//!
//! Physics: with no contact the wheel is a tensioned inextensible ring on the sidewall's elastic
//! foundation, attached to a rigid disc. Linearised about the steady spin, the tread's Fourier
//! modes `e^{i(mφ − ωt)}` decouple (D5.8, D5.9); m = 0 and m = 1 couple to the disc's rigid-body
//! coordinates (θ, X, β: D5.10–D5.12). The simulation integrates the *nonlinear* discrete
//! model with RATTLE; a small single-mode excitation must ring at the analytic frequency, to
//! O(h²) in the node spacing and O(Δt²) in the time step, and the energy must be conserved up to
//! a bounded O(Δt²) oscillation, with the link lengths exact to round-off at every step.
//!
//! The fast tests here run in CI (< 5 s in the test profile). The longer N = 128 study is
//! `#[ignore]`d: `cargo test -p tyre --release --test dynamics_free_ring -- --ignored --nocapture`.

#![allow(clippy::needless_range_loop, clippy::too_many_arguments)]

use std::f64::consts::{PI, TAU};

use tyre::dynamics::{DiscLoads, DiscState, DynamicsError, Rattle, RingModel, State, TreadField};
use tyre::steady::RollingTyre;
use tyre::{Reading, Tyre};

fn passenger() -> (RollingTyre, tyre::MassProperties) {
    let t = Tyre::preset("passenger").unwrap();
    (RollingTyre::new(&t, Reading::Consistent), *t.mass())
}

fn model(n: usize) -> RingModel {
    let (t, m) = passenger();
    RingModel::new(&t, &m, n).unwrap()
}

/// Analytic frequencies of the free ring (D5.8–D5.12), rad/s.
struct Analytic {
    kv: Box<dyn Fn(f64) -> f64>,
    kw: Box<dyn Fn(f64) -> f64>,
    rr3: f64,
    r: f64,
    rho: f64,
    n0: f64,
    n2: f64,
    n3: f64,
    md: f64,
    j1d: f64,
    j2d: f64,
}

impl Analytic {
    fn new() -> Self {
        let (t, mass) = passenger();
        let n = t.coefficients;
        let r = t.tread_radius;
        let rho = mass.tread_density;
        let rr3 = rho * r.powi(3);
        Self {
            kv: Box::new(move |m: f64| {
                (n.n1 + 2.0 * n.n12) * m * m + n.n2 - n.n0 * (1.0 - m * m).powi(2)
            }),
            kw: Box::new(move |m: f64| n.n3 - n.n0 * m * m),
            rr3,
            r,
            rho,
            n0: n.n0,
            n2: n.n2,
            n3: n.n3,
            md: mass.wheel_mass - TAU * rho * r,
            j1d: mass.inertia_vertical - PI * rr3,
            j2d: mass.inertia_axle - TAU * rr3,
        }
    }
    /// In-plane, signed m ≥ 2, disc frame (D5.8).
    fn in_plane(&self, m: f64, om: f64) -> f64 {
        let disc =
            (1.0 + m * m) * (self.kv)(m.abs()) / self.rr3 + om * om * m * m * (m * m - 1.0).powi(2);
        (-2.0 * m * om + disc.sqrt()) / (1.0 + m * m)
    }
    /// Lateral m ≥ 2, disc frame (D5.9).
    fn lateral(&self, m: f64, om: f64) -> f64 {
        ((self.kw)(m) / self.rr3 + m * m * om * om).sqrt()
    }
    /// In-plane m = 0 coupled to θ (D5.10).
    fn in_plane0(&self) -> f64 {
        (TAU * (self.n2 - self.n0) * (1.0 / (TAU * self.rr3) + 1.0 / self.j2d)).sqrt()
    }
    fn mt(&self) -> f64 {
        TAU * self.rho * self.r
    }
    /// In-plane m = 1 coupled to X1/X3, ground frame (D5.11).
    fn in_plane1(&self) -> f64 {
        (PI * (self.kv)(1.0) / (self.r * self.r) * (1.0 / self.mt() + 1.0 / self.md)).sqrt()
    }
    /// Lateral m = 0 coupled to X2 (D5.11).
    fn lateral0(&self) -> f64 {
        (TAU * self.n3 / (self.r * self.r) * (1.0 / self.mt() + 1.0 / self.md)).sqrt()
    }
    /// Lateral m = 1 at rest: tilt (D5.12).
    fn tilt(&self) -> f64 {
        ((self.kw)(1.0) / self.rr3).sqrt()
    }
    /// Lateral m = 1 at rest: yaw coupled to β (D5.12).
    fn yaw(&self) -> f64 {
        (PI * (self.kw)(1.0) * (1.0 / (PI * self.rr3) + 1.0 / self.j1d)).sqrt()
    }
}

/// Angular frequency from the zero crossings of a sampled signal that oscillates about 0
/// (linear interpolation), over the whole number of half periods between the first and the
/// last crossing. (No mean is subtracted: the mean over a non-integer number of periods would
/// bias the crossings.)
fn zero_crossing_frequency(signal: &[f64], dt: f64) -> f64 {
    let mut crossings = Vec::new();
    for i in 1..signal.len() {
        let (a, b) = (signal[i - 1], signal[i]);
        if a == 0.0 || a * b < 0.0 {
            crossings.push(dt * ((i - 1) as f64 + a / (a - b)));
        }
    }
    assert!(
        crossings.len() >= 6,
        "too few zero crossings: {}",
        crossings.len()
    );
    let half_periods = (crossings.len() - 1) as f64;
    PI * half_periods / (crossings[crossings.len() - 1] - crossings[0])
}

/// Angular frequency from the least-squares slope of the unwrapped phase of a complex signal,
/// `arg z(t) = φ0 − ωt`.
fn phase_frequency(z: &[(f64, f64)], dt: f64) -> f64 {
    let mut phase = Vec::with_capacity(z.len());
    let mut last = 0.0;
    let mut offset = 0.0;
    for (i, (re, im)) in z.iter().enumerate() {
        let p = im.atan2(*re);
        if i > 0 {
            let d = p - last;
            if d > PI {
                offset -= TAU;
            } else if d < -PI {
                offset += TAU;
            }
        }
        last = p;
        phase.push(p + offset);
    }
    let n = phase.len() as f64;
    let tm = dt * (n - 1.0) / 2.0;
    let pm = phase.iter().sum::<f64>() / n;
    let (mut sxy, mut sxx) = (0.0, 0.0);
    for (i, p) in phase.iter().enumerate() {
        let t = dt * i as f64 - tm;
        sxy += t * (p - pm);
        sxx += t * t;
    }
    -sxy / sxx
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Family {
    InPlane,
    Lateral,
}

/// A single mode of amplitude `amp`: in-plane `v = A cos(mφ − ωt)`, `u = −v'`, or lateral
/// `w = A cos(mφ − ωt)` (with `sine`, `sin` instead of `cos`), at t = 0, rates from `omega`
/// (0: a standing mode released from rest), relative to a disc spinning at `om`.
fn mode_state(
    model: &RingModel,
    family: Family,
    m: f64,
    amp: f64,
    omega: f64,
    om: f64,
    sine: bool,
) -> State {
    let n = model.nodes();
    let h = model.spacing();
    let mut f = TreadField::zeros(n);
    for j in 0..n {
        let x = m * h * j as f64 + if sine { -0.5 * PI } else { 0.0 };
        let (s, c) = x.sin_cos();
        match family {
            Family::InPlane => {
                f.v[j] = amp * c;
                f.v_dot[j] = amp * omega * s;
                f.u[j] = amp * m * s;
                f.u_dot[j] = -amp * m * omega * c;
            }
            Family::Lateral => {
                f.w[j] = amp * c;
                f.w_dot[j] = amp * omega * s;
            }
        }
    }
    let disc = DiscState {
        spin_rate: om,
        ..DiscState::default()
    };
    model.state_from_tread(disc, &f).unwrap()
}

/// Complex Fourier coefficient `Σ_j x_j e^{−imφ_j}` of v (in-plane) or w (lateral).
fn coefficient(model: &RingModel, st: &State, family: Family, m: f64) -> (f64, f64) {
    let s = model.tread_displacements(st);
    let x = match family {
        Family::InPlane => &s.v,
        Family::Lateral => &s.w,
    };
    let (mut re, mut im) = (0.0, 0.0);
    for (j, xj) in x.iter().enumerate() {
        let (sn, cs) = (m * s.phi[j]).sin_cos();
        re += xj * cs;
        im -= xj * sn;
    }
    (re, im)
}

/// Tread centroid minus disc centre, m: the relative translation of the m = 0, 1 modes.
fn relative_translation(st: &State) -> [f64; 3] {
    let n = st.nodes() as f64;
    let x = st.disc().position;
    let mut c = [0.0; 3];
    for p in st.positions() {
        for k in 0..3 {
            c[k] += p[k] / n;
        }
    }
    [c[0] - x[0], c[1] - x[1], c[2] - x[2]]
}

/// Runs `periods` periods of `omega_guess` at step `dt`, recording `probe` every step; asserts
/// the constraints at every step. Returns the samples.
fn record(
    model: &RingModel,
    mut st: State,
    dt: f64,
    duration: f64,
    mut probe: impl FnMut(&State) -> f64,
) -> Vec<f64> {
    let mut rattle = Rattle::new(model, dt).unwrap();
    let steps = (duration / dt).ceil() as usize;
    let mut out = Vec::with_capacity(steps + 1);
    out.push(probe(&st));
    for _ in 0..steps {
        rattle.step(&mut st).unwrap();
        out.push(probe(&st));
    }
    assert!(model.constraint_residual(&st) < 1e-12);
    out
}

/// Frequency of a standing mode released from rest, by zero crossings of its coefficient.
fn standing_frequency(
    model: &RingModel,
    family: Family,
    m: f64,
    sine: bool,
    om: f64,
    dt: f64,
    periods: f64,
    omega_guess: f64,
) -> f64 {
    let st = mode_state(model, family, m, 1e-4, 0.0, om, sine);
    let duration = periods * TAU / omega_guess;
    let sig = record(model, st, dt, duration, |s| {
        let (re, im) = coefficient(model, s, family, m);
        if sine {
            -im
        } else {
            re
        }
    });
    zero_crossing_frequency(&sig, dt)
}

#[test]
fn analytic_table_reproduces_the_derivation() {
    // The frequency formulas above against the table D5.13 (default tyre), to 0.01 rad/s.
    let a = Analytic::new();
    let om = 20.0 / a.r;
    for (got, want) in [
        (a.in_plane(2.0, 0.0), 532.48),
        (a.lateral(2.0, 0.0), 423.92),
        (a.in_plane(3.0, 0.0), 573.74),
        (a.lateral(3.0, 0.0), 447.12),
        (a.in_plane0(), 334.80),
        (a.in_plane1(), 492.90),
        (a.lateral0(), 451.29),
        (a.tilt(), 409.37),
        (a.yaw(), 522.94),
        (a.in_plane(2.0, om), 486.92),
        (a.in_plane(-2.0, om), 588.99),
        (a.in_plane(3.0, om), 555.54),
        (a.in_plane(-3.0, om), 632.10),
        (a.lateral(2.0, om), 442.71),
        (a.lateral(3.0, om), 486.36),
    ] {
        assert!((got - want).abs() < 0.01, "{got} vs {want}");
    }
}

#[test]
fn free_vibration_at_rest_matches_the_analytic_frequencies() {
    // Check 2 at Ω = 0, N = 64, Δt = 0.1 ms (ωΔt ≤ 0.06: Verlet's own error (ωΔt)²/24 ≤ 1.4e-4).
    // The discrete model's spatial error at N = 64 is ≤ 1.2e-3 for m ≤ 3 (script N), so 0.5 %
    // is met with margin; m = 0, 1 are exact in N (rigid relative motions).
    let n = 64;
    let model = model(n);
    let a = Analytic::new();
    let dt = 1e-4;
    let mut rows = Vec::new();
    for m in [2.0, 3.0] {
        let w = a.in_plane(m, 0.0);
        rows.push((
            format!("in-plane m = {m}"),
            standing_frequency(&model, Family::InPlane, m, false, 0.0, dt, 10.0, w),
            w,
        ));
        let w = a.lateral(m, 0.0);
        rows.push((
            format!("lateral m = {m}"),
            standing_frequency(&model, Family::Lateral, m, false, 0.0, dt, 10.0, w),
            w,
        ));
    }
    // Lateral m = 1: tilt (w = sin φ, uncoupled, camber locked) and yaw (w = cos φ, with β).
    let w = a.tilt();
    rows.push((
        "lateral m = 1 tilt".into(),
        standing_frequency(&model, Family::Lateral, 1.0, true, 0.0, dt, 10.0, w),
        w,
    ));
    let w = a.yaw();
    rows.push((
        "lateral m = 1 yaw (β)".into(),
        standing_frequency(&model, Family::Lateral, 1.0, false, 0.0, dt, 10.0, w),
        w,
    ));
    // In-plane m = 0: uniform v, coupled with θ.
    let w = a.in_plane0();
    rows.push((
        "in-plane m = 0 (θ)".into(),
        standing_frequency(&model, Family::InPlane, 0.0, false, 0.0, dt, 10.0, w),
        w,
    ));
    // In-plane m = 1 (X3) and lateral m = 0 (X2): relative translation of tread and disc.
    let w = a.in_plane1();
    let st = mode_state(&model, Family::InPlane, 1.0, 1e-4, 0.0, 0.0, false);
    let sig = record(&model, st, dt, 10.0 * TAU / w, |s| {
        relative_translation(s)[2]
    });
    rows.push((
        "in-plane m = 1 (X3)".into(),
        zero_crossing_frequency(&sig, dt),
        w,
    ));
    let w = a.lateral0();
    let st = mode_state(&model, Family::Lateral, 0.0, 1e-4, 0.0, 0.0, false);
    let sig = record(&model, st, dt, 10.0 * TAU / w, |s| {
        relative_translation(s)[1]
    });
    rows.push((
        "lateral m = 0 (X2)".into(),
        zero_crossing_frequency(&sig, dt),
        w,
    ));
    eprintln!("free ring at rest, N = {n}, dt = {dt} s:");
    for (name, got, want) in &rows {
        let err = (got - want) / want;
        eprintln!(
            "  {name:24} simulated {got:9.3} rad/s, analytic {want:9.3} rad/s, error {err:+.2e}"
        );
        // The claimed level (README, D5.27): within 0.1 % (measured worst 8.9e-4).
        assert!(err.abs() < 1e-3, "{name}: {got} vs {want}");
        assert!(err.abs() < 5e-3, "{name}: {got} vs {want}");
    }
}

#[test]
fn free_vibration_at_20_m_s_in_the_disc_frame() {
    // Check 2 at c = 20 m/s, from the steady spin plus one travelling wave e^{i(mφ − ωt)} in the
    // disc frame (initial rates from the analytic ω, so the counter-rotating wave is not
    // excited). The complex coefficient Σ v_j e^{−imφ_j} then turns at −ω: Coriolis splits
    // ±m in-plane (Bryan's effect); lateral waves are not split in the disc frame.
    let n = 64;
    let model = model(n);
    let a = Analytic::new();
    let om = 20.0 / a.r;
    let dt = 1e-4;
    let mut rows = Vec::new();
    for (family, m) in [
        (Family::InPlane, 2.0),
        (Family::InPlane, -2.0),
        (Family::InPlane, 3.0),
        (Family::InPlane, -3.0),
        (Family::Lateral, 2.0),
        (Family::Lateral, -2.0),
        (Family::Lateral, 3.0),
    ] {
        let w = match family {
            Family::InPlane => a.in_plane(m, om),
            Family::Lateral => a.lateral(m.abs(), om),
        };
        let st = mode_state(&model, family, m, 1e-4, w, om, false);
        let mut z = Vec::new();
        let steps = (10.0 * TAU / w / dt).ceil() as usize;
        let mut rattle = Rattle::new(&model, dt).unwrap();
        let mut st = st;
        z.push(coefficient(&model, &st, family, m));
        for _ in 0..steps {
            rattle.step(&mut st).unwrap();
            z.push(coefficient(&model, &st, family, m));
        }
        rows.push((format!("{family:?} m = {m:+}"), phase_frequency(&z, dt), w));
    }
    // The disc-coupled m = 0 modes do not depend on Ω; m = 1 in-plane is Ω-free in the ground
    // frame (the relative translation of a spinning ring has no gyroscopic coupling).
    let w = a.in_plane0();
    rows.push((
        "in-plane m = 0 (θ)".into(),
        standing_frequency(&model, Family::InPlane, 0.0, false, om, dt, 10.0, w),
        w,
    ));
    let w = a.in_plane1();
    let st = mode_state(&model, Family::InPlane, 1.0, 1e-4, 0.0, om, false);
    let sig = record(&model, st, dt, 10.0 * TAU / w, |s| {
        relative_translation(s)[2]
    });
    rows.push((
        "in-plane m = 1 (X3, ground)".into(),
        zero_crossing_frequency(&sig, dt),
        w,
    ));
    let w = a.lateral0();
    let st = mode_state(&model, Family::Lateral, 0.0, 1e-4, 0.0, om, false);
    let sig = record(&model, st, dt, 10.0 * TAU / w, |s| {
        relative_translation(s)[1]
    });
    rows.push((
        "lateral m = 0 (X2)".into(),
        zero_crossing_frequency(&sig, dt),
        w,
    ));
    eprintln!("free ring at 20 m/s (Ω = {om:.3} rad/s), disc frame, N = {n}, dt = {dt} s:");
    for (name, got, want) in &rows {
        let err = (got - want) / want;
        eprintln!(
            "  {name:28} simulated {got:9.3} rad/s, analytic {want:9.3} rad/s, error {err:+.2e}"
        );
        // The claimed level (README, D5.27): within 0.1 % (measured worst 8.9e-4).
        assert!(err.abs() < 1e-3, "{name}: {got} vs {want}");
        assert!(err.abs() < 5e-3, "{name}: {got} vs {want}");
    }
}

/// Free wheel at 20 m/s with in-plane m = 3 and lateral m = 2 standing perturbations of
/// amplitude 2e-3 (the script's block R), run for `duration` s at `dt`: returns
/// `(E0, spin energy, max |E − E0|, drift of the mean between the halves, max constraint residual)`.
fn energy_run(n: usize, dt: f64, duration: f64) -> (f64, f64, f64, f64, f64) {
    let model = model(n);
    let om = 20.0 / model.radius();
    let h = model.spacing();
    let mut f = TreadField::zeros(n);
    for j in 0..n {
        let p = h * j as f64;
        f.v[j] = 2e-3 * (3.0 * p).cos();
        f.u[j] = 3.0 * 2e-3 * (3.0 * p).sin();
        f.w[j] = 2e-3 * (2.0 * p).cos();
    }
    let disc = DiscState {
        spin_rate: om,
        ..DiscState::default()
    };
    let mut st = model.state_from_tread(disc, &f).unwrap();
    let spin = model.energy(&model.spin_up(20.0).unwrap());
    let e0 = model.energy(&st);
    let mut rattle = Rattle::new(&model, dt).unwrap();
    let steps = (duration / dt).round() as usize;
    let (mut worst, mut cmax) = (0.0_f64, 0.0_f64);
    let (mut first, mut second) = (0.0, 0.0);
    for i in 0..steps {
        rattle.step(&mut st).unwrap();
        cmax = cmax.max(model.constraint_residual(&st));
        let e = model.energy(&st) - e0;
        worst = worst.max(e.abs());
        if i < steps / 2 {
            first += e;
        } else {
            second += e;
        }
    }
    let drift = (second - first) / (steps / 2) as f64;
    (e0, spin, worst, drift, cmax)
}

#[test]
fn energy_is_conserved_to_a_bounded_second_order_error() {
    // Check 3: RATTLE is symplectic, so with no contact and no dissipation it conserves a
    // modified energy: |E − E0| stays bounded, O(Δt²), with no drift, and the links stay exact
    // to round-off at every step. N = 64 at the production step 0.8·2/ω_max(20 m/s) (D5.20),
    // 10⁴ steps (≈ 9 s, ≈ 700 periods of the lowest mode); then Δt/2 over the same time.
    let n = 64;
    let m = model(n);
    let dt = 0.8 * 2.0 / m.omega_max(20.0);
    let duration = 1e4 * dt;
    let (e0, spin, err1, drift1, c1) = energy_run(n, dt, duration);
    let (_, _, err2, drift2, c2) = energy_run(n, 0.5 * dt, duration);
    let vib = e0 - spin;
    eprintln!(
        "energy, N = {n}, {duration:.2} s: E0 = {e0:.4} J (spin {spin:.4} J, vibration {vib:.4e} J)\n  \
         dt = {:.3} ms: max|E − E0|/E0 = {:.2e} ({:.2e} of the vibration energy), drift of the mean {:.1e}/E0, constraints {c1:.1e}\n  \
         dt = {:.3} ms: max|E − E0|/E0 = {:.2e} ({:.2e} of the vibration energy), drift of the mean {:.1e}/E0, constraints {c2:.1e}\n  \
         ratio {:.3} (4 for O(Δt²))",
        dt * 1e3,
        err1 / e0,
        err1 / vib,
        drift1 / e0,
        0.5 * dt * 1e3,
        err2 / e0,
        err2 / vib,
        drift2 / e0,
        err1 / err2
    );
    assert!(err1 / e0 < 5e-4, "energy error {}", err1 / e0);
    assert!((3.5..4.5).contains(&(err1 / err2)), "ratio {}", err1 / err2);
    assert!(
        drift1.abs() < 0.1 * err1 && drift2.abs() < 0.1 * err2,
        "drift"
    );
    assert!(c1 < 1e-12 && c2 < 1e-12, "constraints {c1} {c2}");
}

#[test]
fn frequency_converges_at_second_order_in_n_and_in_dt() {
    // D5.5: the central differences and the link constraints are second order in h; Verlet is
    // second order in Δt. In N: lateral and in-plane m = 2 at rest, N = 16, 32, 64, at Δt = 10 µs
    // (Verlet error 1e-6, below 1 % of the N = 64 spatial error). In Δt: in-plane m = 2 at
    // N = 32 with Δt = 0.4, 0.2, 0.1 ms, order log2 of the ratio of successive differences.
    let a = Analytic::new();
    let mut report = String::new();
    for (family, w) in [
        (Family::Lateral, a.lateral(2.0, 0.0)),
        (Family::InPlane, a.in_plane(2.0, 0.0)),
    ] {
        let errs: Vec<f64> = [16, 32, 64]
            .iter()
            .map(|&n| {
                let got = standing_frequency(&model(n), family, 2.0, false, 0.0, 1e-5, 6.0, w);
                (got - w) / w
            })
            .collect();
        let orders = [
            (errs[0] / errs[1]).abs().log2(),
            (errs[1] / errs[2]).abs().log2(),
        ];
        report += &format!(
            "  {family:?} m = 2, N = 16/32/64: errors {:+.3e} {:+.3e} {:+.3e}, orders {:.2} {:.2}\n",
            errs[0], errs[1], errs[2], orders[0], orders[1]
        );
        assert!(orders.iter().all(|o| (1.8..2.25).contains(o)), "{orders:?}");
    }
    let m32 = model(32);
    let w = a.in_plane(2.0, 0.0);
    let f: Vec<f64> = [4e-4, 2e-4, 1e-4]
        .iter()
        .map(|&dt| standing_frequency(&m32, Family::InPlane, 2.0, false, 0.0, dt, 20.0, w))
        .collect();
    let order = ((f[0] - f[1]) / (f[1] - f[2])).abs().log2();
    report += &format!(
        "  in-plane m = 2, N = 32, dt = 0.4/0.2/0.1 ms: {:.4} {:.4} {:.4} rad/s, order {order:.2}\n",
        f[0], f[1], f[2]
    );
    eprint!("convergence:\n{report}");
    assert!((1.8..2.2).contains(&order), "{order}");
}

#[test]
fn the_complete_second_order_potential_emerges_with_the_exact_constraints() {
    // D5.4: V = h Σ[n0 u + ½n1 u² + ½n2 v² + ½n3 w² + n12 (Du) v] contains no tension term, yet
    // on the constraint manifold u = −v' − ½[(v + v'')² + w'²] + O(3), so n0 Σ u supplies the
    // membrane energy −½n0∫[(v + v'')² + w'²] of D1.11. For small constraint-satisfying fields
    // V must equal Π_c of D1.11 (derived::complete_potential) up to O(A) relative (cubic terms)
    // and O(h²) (differences vs the exact derivatives). Without the tension part the lateral
    // m = 2 energy would be 9 % low, so this separates the two.
    let n = 128;
    let model = model(n);
    let coeffs = model.coefficients();
    for (family, m) in [
        (Family::InPlane, 2.0),
        (Family::InPlane, 3.0),
        (Family::Lateral, 2.0),
        (Family::Lateral, 3.0),
    ] {
        let mut rel = Vec::new();
        for amp in [1e-3, 5e-4] {
            let st = mode_state(&model, family, m, amp, 0.0, 0.0, false);
            let s = model.tread_displacements(&st);
            let pi_c = tyre::derived::complete_potential(&coeffs, &s.v, &s.w).unwrap();
            let v = model.potential_energy(&st);
            rel.push(v / pi_c - 1.0);
        }
        eprintln!(
            "{family:?} m = {m}: V/Π_c − 1 = {:+.2e} (A = 1e-3), {:+.2e} (A = 5e-4)",
            rel[0], rel[1]
        );
        assert!(rel.iter().all(|r| r.abs() < 3e-3), "{rel:?}");
    }
}

#[test]
fn potential_gradient_matches_finite_differences() {
    // The forces of D5.4 (on the nodes, and the resultants on X, β, θ) are the exact gradient
    // of V: compare with central differences at a generic deformed, yawed, spun state.
    let n = 16;
    let model = model(n);
    let h = model.spacing();
    let mut f = TreadField::zeros(n);
    for j in 0..n {
        let p = h * j as f64;
        f.u[j] = 0.01 * (2.0 * p).sin() + 0.003 * p.cos();
        f.v[j] = 0.005 * (3.0 * p).cos() + 0.002;
        f.w[j] = 0.008 * (2.0 * p + 0.3).cos() + 0.001;
    }
    let disc = DiscState {
        position: [0.01, -0.02, 0.03],
        yaw: 0.2,
        spin: 0.7,
        ..DiscState::default()
    };
    let st = model.state_from_tread(disc, &f).unwrap();
    let (g, dg) = model.potential_gradient(&st).unwrap();
    let eps = 1e-7;
    let scale = g.iter().flatten().fold(0.0_f64, |a, b| a.max(b.abs()));
    for j in [0, 5, 11] {
        for k in 0..3 {
            let mut p = st.clone();
            p.positions_mut()[j][k] += eps;
            let mut q = st.clone();
            q.positions_mut()[j][k] -= eps;
            let fd = (model.potential_energy(&p) - model.potential_energy(&q)) / (2.0 * eps);
            assert!(
                (fd - g[j][k]).abs() < 1e-6 * scale,
                "node {j}.{k}: {fd} vs {}",
                g[j][k]
            );
        }
    }
    let shift = |i: usize, e: f64| {
        let mut s = st.clone();
        let mut d = s.disc();
        match i {
            0..=2 => d.position[i] += e,
            3 => d.yaw += e,
            _ => d.spin += e,
        }
        s.set_disc(d);
        model.potential_energy(&s)
    };
    for (i, want) in dg.iter().enumerate() {
        let fd = (shift(i, eps) - shift(i, -eps)) / (2.0 * eps);
        assert!(
            (fd - want).abs() < 1e-6 * scale.max(want.abs()),
            "disc {i}: {fd} vs {want}"
        );
    }
}

#[test]
fn steady_spin_is_an_equilibrium_with_the_preload_tension() {
    // D5.7: the undeformed ring spinning at Ω is an exact equilibrium; the links carry
    // T0 + ρc² (times h/(2 sin(h/2)) on the polygon; D5.6: 794.6 N at rest for N = 128).
    let n = 128;
    let model = model(n);
    let (t, mass) = passenger();
    let t0 = -t.coefficients.n0 / t.tread_radius;
    let h = model.spacing();
    for c in [0.0, 20.0] {
        let mut st = model.spin_up(c).unwrap();
        let want = (t0 + mass.tread_density * c * c) * h / (2.0 * (0.5 * h).sin());
        let tension = model.link_tensions(&st).unwrap();
        for tk in &tension {
            assert!((tk - want).abs() < 1e-9 * want, "{tk} vs {want}");
        }
        let mut rattle = Rattle::new(&model, 0.8 * model.dt_max(c)).unwrap();
        rattle.run(&mut st, 2000).unwrap();
        let s = model.tread_displacements(&st);
        let worst = s.u.iter().chain(&s.w).fold(0.0_f64, |a, b| a.max(b.abs()));
        eprintln!("c = {c} m/s: link tension {:.3} N (T0 + ρc² = {:.3} N); after 2000 steps max|u|, |w| = {worst:.1e}", tension[0], t0 + mass.tread_density * c * c);
        assert!(worst < 1e-9, "{worst}");
        assert!(model.constraint_residual(&st) < 1e-12);
    }
}

#[test]
fn applied_loads_accelerate_the_whole_wheel() {
    // Free mode (D5.23): a constant P and M2 on the disc. The centre of mass of the whole wheel
    // (disc m_d plus tread 2πρr: total m, D5.2) falls as −P t²/(2m) exactly, the total angular
    // momentum about the axle grows as M2 t, and the energy T + V + P X3 − M2 θ is conserved.
    let n = 32;
    let loads = DiscLoads {
        p: 300.0,
        m2: 50.0,
        ..DiscLoads::default()
    };
    let model = model(n).with_loads(loads).unwrap();
    let (_, mass) = passenger();
    let mut st = model.spin_up(5.0).unwrap();
    let l0 = angular_momentum(&model, &st);
    let e0 = model.energy(&st);
    let dt = 2e-4;
    let mut rattle = Rattle::new(&model, dt).unwrap();
    rattle.run(&mut st, 500).unwrap();
    let t = st.time();
    let (md, _, _) = model.disc_mass_properties();
    let z = (md * st.disc().position[2]
        + model.node_mass() * st.positions().iter().map(|p| p[2]).sum::<f64>())
        / mass.wheel_mass;
    let want = -0.5 * loads.p * t * t / mass.wheel_mass;
    assert!((z - want).abs() < 1e-9 * want.abs(), "{z} vs {want}");
    let dl = angular_momentum(&model, &st) - l0;
    assert!(
        (dl - loads.m2 * t).abs() < 1e-9 * loads.m2 * t,
        "{dl} vs {}",
        loads.m2 * t
    );
    let de = (model.energy(&st) - e0) / e0;
    assert!(de.abs() < 1e-5, "{de}");
}

/// Angular momentum about the axle direction through the centre of mass (β = 0: about l2), kg·m²/s.
fn angular_momentum(model: &RingModel, st: &State) -> f64 {
    let (_, _, j2d) = model.disc_mass_properties();
    let x = st.disc().position;
    let mut l = j2d * st.disc().spin_rate;
    for (p, v) in st.positions().iter().zip(st.velocities()) {
        let d = [p[0] - x[0], p[2] - x[2]];
        // (d × v)·e_y = d_z v_x − d_x v_z
        l += model.node_mass() * (d[1] * v[0] - d[0] * v[2]);
    }
    l
}

#[test]
fn bad_inputs_are_errors_not_panics() {
    let (t, mass) = passenger();
    for n in [0, 6, 7, 9, 63] {
        assert!(matches!(
            RingModel::new(&t, &mass, n),
            Err(DynamicsError::InvalidNodes { nodes }) if nodes == n
        ));
    }
    let light = tyre::MassProperties {
        inertia_axle: 0.3,
        ..mass
    };
    let err = RingModel::new(&t, &light, 64).unwrap_err();
    assert!(
        matches!(
            err,
            DynamicsError::NonPositiveDiscProperty {
                field: "mass.inertia_axle",
                ..
            }
        ),
        "{err}"
    );
    eprintln!("{err}");
    let light = tyre::MassProperties {
        inertia_vertical: 0.1,
        ..mass
    };
    assert!(matches!(
        RingModel::new(&t, &light, 64),
        Err(DynamicsError::NonPositiveDiscProperty {
            field: "mass.inertia_vertical",
            ..
        })
    ));
    let light = tyre::MassProperties {
        wheel_mass: 3.0,
        ..mass
    };
    let t3 = RollingTyre {
        wheel_mass: 3.0,
        ..t
    };
    assert!(matches!(
        RingModel::new(&t3, &light, 64),
        Err(DynamicsError::NonPositiveDiscProperty {
            field: "mass.wheel_mass",
            ..
        })
    ));
    let model = RingModel::new(&t, &mass, 64).unwrap();
    assert!(matches!(
        Rattle::new(&model, 1.0),
        Err(DynamicsError::TimeStepTooLarge { .. })
    ));
    assert!(matches!(
        Rattle::new(&model, f64::NAN),
        Err(DynamicsError::InvalidInput { .. })
    ));
    // A step that is stable at rest but not at 20 m/s.
    let mut st = model.spin_up(20.0).unwrap();
    let mut rattle = Rattle::new(&model, model.dt_max(0.0)).unwrap();
    assert!(matches!(
        rattle.step(&mut st),
        Err(DynamicsError::TimeStepTooLarge { .. })
    ));
    assert!(matches!(
        model.spin_up(f64::INFINITY),
        Err(DynamicsError::InvalidInput { .. })
    ));
    let short = TreadField::zeros(10);
    assert!(matches!(
        model.state_from_tread(DiscState::default(), &short),
        Err(DynamicsError::LengthMismatch {
            expected: 64,
            got: 10,
            ..
        })
    ));
    let other = RingModel::new(&t, &mass, 32).unwrap().spin_up(0.0).unwrap();
    let mut other = other;
    assert!(matches!(
        rattle.step(&mut other),
        Err(DynamicsError::LengthMismatch { .. })
    ));
}

#[test]
#[ignore = "longer study: cargo test -p tyre --release --test dynamics_free_ring -- --ignored --nocapture"]
fn free_vibration_at_n_128_and_energy_over_a_long_run() {
    // The N = 128 figures of check 2 (the spec's production resolution: ≤ 0.13 % for m ≤ 5) and
    // check 3 over 10⁵ steps at the production step.
    let n = 128;
    let model = model(n);
    let a = Analytic::new();
    let dt = 5e-5;
    for m in [2.0, 3.0, 4.0, 5.0] {
        for (family, w) in [
            (Family::InPlane, a.in_plane(m, 0.0)),
            (Family::Lateral, a.lateral(m, 0.0)),
        ] {
            let got = standing_frequency(&model, family, m, false, 0.0, dt, 10.0, w);
            let err = (got - w) / w;
            eprintln!(
                "N = 128, rest, {family:?} m = {m}: {got:.3} vs {w:.3} rad/s, error {err:+.2e}"
            );
            assert!(err.abs() < 5e-3);
            // D5.13's claim at N = 128: ≤ 0.13 % for m ≤ 5.
            assert!(err.abs() < 1.3e-3, "{family:?} m = {m}: {err:+.2e}");
        }
    }
    let dt = 0.8 * 2.0 / model.omega_max(20.0);
    let (e0, _, err, drift, c) = energy_run(n, dt, 1e5 * dt);
    eprintln!(
        "N = 128, 1e5 steps of {:.3} ms: max|E − E0|/E0 = {:.2e}, drift {:.1e}, constraints {c:.1e}",
        dt * 1e3,
        err / e0,
        drift / e0
    );
    assert!(err / e0 < 5e-4 && drift.abs() < 0.1 * err && c < 1e-12);
}
