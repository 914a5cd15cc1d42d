//! The deformed sidewall surface `R(φ, ψ)` of a steady state, or of one instant of a
//! simulation, as a triangle mesh (physics only; the file formats live in the command-line
//! crate).
//!
//! Every point is (1.1), [`point_from_displacement`], with the second-order sidewall
//! displacement [`Sidewall::displacement`] driven by the tread fields `U, V, W` at that point's
//! `α`: those of [`SteadyState::shape`] ([`deformed_sidewall`]), or any [`TreadShape`]
//! ([`deformed_sidewall_of`]), e.g. one made from the node samples of a simulation by
//! [`tread_shape_from_nodes`].
//!
//! ## Frame
//! Ground-fixed, right-handed, metres, **origin on the ground plane directly under the wheel
//! centre**: `x` along the wheel's heading (forward, the side `α < 0`), `y` along the axle (the
//! side `ψ > 0`), `z` up. It is the disc frame `Cxyz` of (1.1) at `t = 0` (`θ = 0`, so
//! `φ = α + π/2`, D3.1) shifted up by the height of the centre `X3 = r(1 − d2)`; the `x` axis is
//! the wheel plane's heading, not the velocity of the centre (they differ by the slip angle ε).
//! At true scale (`scale = 1`) the tread points in the contact arc are on the ground, `z = 0`.
//! For a simulation snapshot the frame is the disc's at that instant, yawed with it: the world
//! (inertial) position of a mesh point `p` is `(X1, X2, 0) + Γ3(β) p`, with the centre
//! `X = (X1, X2, X3)`, `X3` the `centre_height`, and the yaw `β` (D5.1). The spin θ does not
//! enter the frame: it only places the material nodes at `α = φ + θ − π/2`.
//! The model's contact is a line (the tread), so the sidewall beside it is not held by the
//! ground: in the contact it dips slightly below `z = 0` next to the tread line (by about 7% of
//! the deflection `r d2` for the passenger preset), since the fibre slope `f'` has a kink at
//! `ψ = 0`.
//!
//! ## Scale
//! Real displacements are small, so the mesh can exaggerate them: with `scale = K` every
//! point is `undeformed + K · (deformed − undeformed)`, where both are in the frame above (the
//! wheel centre stays at its true height `r(1 − d2)`). `z` is then the exaggerated height
//! above the true ground. A contact point whose undeformed position is at height `z0 ≤ 0`
//! (the undeformed tyre on the same axle dips `r d2` into the ground) is drawn at
//! `(1 − K) z0`: the contact edges stay near the ground and the flattened patch appears
//! pushed in, up to `(K − 1) r d2` at its middle. [`SurfaceMesh::displacement_magnitude`]
//! is always the true displacement.
//!
//! ## Layout
//! `n_phi` columns of constant `α` (uniform, `α_i = −π + 2π i / n_phi`, so an even `n_phi` has
//! a column at the bottom `α = 0`), `n_psi` rows of constant `ψ` (uniform from the bead `−ψ0`
//! to the bead `+ψ0`; `n_psi` is odd so that a row lies exactly on the tread line `ψ = 0`,
//! where the fibres kink). Point `(i, j)` (column `i`, row `j`) has index `i · n_psi + j`.
//! The surface is closed around the circumference (column `n_phi − 1` joins column 0) and open
//! at the beads (the rim is not part of it). Triangles are wound counter-clockwise seen from
//! outside the tube, so `(p1 − p0) × (p2 − p0)` points along the outward normal `η1`.

use crate::geometry::{wrap_angle, TorusGeometry};
use crate::sidewall::{point_from_displacement, Sidewall, SidewallDisplacement, TreadDisplacement};
use crate::steady::{SteadyState, TreadShape};
use crate::vec3::{cross, dot, sub};

use std::f64::consts::{PI, TAU};

/// Default number of columns around the circumference (1° apart).
pub const DEFAULT_N_PHI: usize = 360;
/// Default number of rows across the sidewall, bead to bead (odd).
pub const DEFAULT_N_PSI: usize = 41;
/// Largest number of points of one mesh. A point costs about 170 bytes of VTU (positions,
/// displacements, flags and its two triangles as text) and 85 bytes of binary glTF, plus about
/// 120 bytes of [`SurfaceMesh`] while it is built: 2 million points make a 0.34 GB VTU file.
pub const MAX_POINTS: usize = 2_000_000;
/// Output bytes a point costs in the largest format (VTU), for the estimate in the messages.
const VTU_BYTES_PER_POINT: f64 = 170.0;
/// Range of the displacement scale factor: beyond it the drawing is either the undeformed
/// tyre to within a micrometre or leaves the f32 range of the output formats.
pub const SCALE_RANGE: (f64, f64) = (1e-6, 1e6);
/// Largest drawn displacement (scale × true displacement), in tread radii: a drawing whose
/// points move further than this from the tyre is not a picture of it.
pub const MAX_DRAWN_DISPLACEMENT: f64 = 10.0;

/// Why a mesh could not be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum MeshError {
    /// An input is outside its valid range.
    #[error("{field} = {value} is not valid: {range}")]
    InvalidInput {
        /// Name of the input (`scale`, `n_phi`, `n_psi`).
        field: &'static str,
        /// Value given.
        value: f64,
        /// Valid range.
        range: String,
    },
    /// The tread shape (of a steady state or built from node samples) cannot be interpolated.
    #[error("the tread shape is not usable: {reason}")]
    InvalidShape {
        /// What is wrong.
        reason: String,
    },
    /// An array of node samples has a different length from the material angles `phi`.
    #[error("{field} has {got} samples, expected {expected} (one per node of phi)")]
    LengthMismatch {
        /// Name of the array (`u`, `v`, `w`).
        field: &'static str,
        /// Number of nodes, `phi.len()`.
        expected: usize,
        /// Its length.
        got: usize,
    },
}

/// The deformed sidewall surface of a steady state or of one instant of a simulation (see the
/// module docs for frame and layout).
#[derive(Debug, Clone, PartialEq)]
pub struct SurfaceMesh {
    /// Deformed positions at the requested scale, m, ground frame (z up, ground `z = 0`).
    pub positions: Vec<[f64; 3]>,
    /// Undeformed positions (the inflated torus section on the same axle), m, same frame.
    pub undeformed: Vec<[f64; 3]>,
    /// `|deformed − undeformed|` at true scale, m.
    pub displacement_magnitude: Vec<f64>,
    /// Whether the point's column (its `α`) lies in the contact arc `[α1, α2]`.
    pub in_contact: Vec<bool>,
    /// Triangles (indices into the point arrays), wound so their normals point out of the tube.
    pub triangles: Vec<[u32; 3]>,
    /// Number of columns (around the circumference).
    pub n_phi: usize,
    /// Number of rows (across the sidewall, bead to bead).
    pub n_psi: usize,
    /// `α` of each column, rad (`φ = α + π/2`).
    pub alpha: Vec<f64>,
    /// `ψ` of each row, rad, from `−ψ0` to `ψ0`; row `n_psi / 2` is exactly 0.
    pub psi: Vec<f64>,
    /// The displacement scale factor used for [`SurfaceMesh::positions`].
    pub scale: f64,
    /// Height of the wheel centre above the ground, m: `r(1 − d2)` of a steady state, the
    /// `centre_height` given to [`deformed_sidewall_of`] (the disc's `X3`) otherwise.
    pub centre_height: f64,
}

impl SurfaceMesh {
    /// The largest displacement magnitude of the mesh, m (true scale; 0 for an empty mesh).
    pub fn max_displacement(&self) -> f64 {
        self.displacement_magnitude
            .iter()
            .copied()
            .fold(0.0, f64::max)
    }

    /// Index of point `(i_phi, j_psi)`.
    pub fn index(&self, i_phi: usize, j_psi: usize) -> usize {
        i_phi * self.n_psi + j_psi
    }

    /// The row index of the tread line `ψ = 0`.
    pub fn tread_row(&self) -> usize {
        self.n_psi / 2
    }

    /// Unit vertex normals of the surface through `points` (the mesh's own
    /// [`SurfaceMesh::positions`] or [`SurfaceMesh::undeformed`]): the area-weighted mean of the
    /// adjacent triangles' normals, pointing out of the tube.
    pub fn vertex_normals(&self, points: &[[f64; 3]]) -> Vec<[f64; 3]> {
        let mut normals = vec![[0.0; 3]; points.len()];
        for t in &self.triangles {
            let [p0, p1, p2] = t.map(|k| points[k as usize]);
            let n = cross(sub(p1, p0), sub(p2, p0));
            for &k in t {
                for c in 0..3 {
                    normals[k as usize][c] += n[c];
                }
            }
        }
        normals
            .into_iter()
            .map(|n| {
                let len = dot(n, n).sqrt();
                if len > 0.0 {
                    n.map(|c| c / len)
                } else {
                    n
                }
            })
            .collect()
    }

    /// Volume enclosed by the surface through `points` and the rim (the cylinder joining the
    /// two bead circles), m³, by the divergence theorem: `Σ p0 · (p1 × p2) / 6` over the
    /// triangles of the closed surface. Positive when the triangles are wound outward.
    pub fn enclosed_volume(&self, points: &[[f64; 3]]) -> f64 {
        let tet = |a: usize, b: usize, c: usize| dot(points[a], cross(points[b], points[c])) / 6.0;
        let sidewall: f64 = self
            .triangles
            .iter()
            .map(|t| tet(t[0] as usize, t[1] as usize, t[2] as usize))
            .sum();
        // The rim continues the meridian from the bead at +ψ0 (row n_psi − 1) back to −ψ0.
        let (top, bottom) = (self.n_psi - 1, 0);
        let rim: f64 = (0..self.n_phi)
            .map(|i| {
                let next = (i + 1) % self.n_phi;
                let (a, b) = (self.index(i, top), self.index(next, top));
                let (c, d) = (self.index(next, bottom), self.index(i, bottom));
                tet(a, b, c) + tet(a, c, d)
            })
            .sum();
        sidewall + rim
    }

    /// Smallest and largest coordinates of `points`, `([x, y, z], [x, y, z])`.
    pub fn bounds(points: &[[f64; 3]]) -> ([f64; 3], [f64; 3]) {
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [f64::NEG_INFINITY; 3];
        for p in points {
            for c in 0..3 {
                lo[c] = lo[c].min(p[c]);
                hi[c] = hi[c].max(p[c]);
            }
        }
        (lo, hi)
    }
}

/// Periodic interpolation of the tread fields of a [`TreadShape`].
///
/// Linear in `α` between neighbouring samples, but of the tread point's position in the wheel
/// plane rather than of `U, V` themselves: `H = (1 + U) cos α − V sin α` (height below the
/// centre / r) and `L = (1 + U) sin α + V cos α` (D3.3), then `1 + U = H cos α + L sin α`,
/// `V = −H sin α + L cos α`; `W` directly. In the contact `H = 1 − d2` and `L` is linear in α
/// (D3.3), and the contact edges are samples of the shape, so the interpolated contact is
/// exactly flat and on the ground.
#[derive(Debug, Clone)]
pub struct TreadInterpolator {
    alpha: Vec<f64>,
    h: Vec<f64>,
    l: Vec<f64>,
    w: Vec<f64>,
}

impl TreadInterpolator {
    /// Checks `shape` (equal lengths, at least two samples, α non-decreasing over at most one
    /// revolution, finite values) and prepares the interpolation.
    pub fn new(shape: &TreadShape) -> Result<Self, MeshError> {
        let n = shape.alpha.len();
        let bad = |reason: String| Err(MeshError::InvalidShape { reason });
        if n < 2 {
            return bad(format!("{n} samples, at least 2 needed"));
        }
        if [
            shape.radial.len(),
            shape.circumferential.len(),
            shape.lateral.len(),
        ]
        .iter()
        .any(|&m| m != n)
        {
            return bad("the α, U, V, W arrays have different lengths".into());
        }
        let finite = shape
            .alpha
            .iter()
            .chain(&shape.radial)
            .chain(&shape.circumferential)
            .chain(&shape.lateral)
            .all(|x| x.is_finite());
        if !finite {
            return bad("a sample is not finite".into());
        }
        if shape.alpha.windows(2).any(|w| w[1] < w[0]) {
            return bad("α is not increasing".into());
        }
        let span = shape.alpha[n - 1] - shape.alpha[0];
        if span > TAU * (1.0 + 1e-12) || span <= 0.0 {
            return bad(format!("α spans {span} rad, expected one revolution"));
        }
        let (mut h, mut l) = (Vec::with_capacity(n), Vec::with_capacity(n));
        for k in 0..n {
            let (s, c) = shape.alpha[k].sin_cos();
            let (a, v) = (1.0 + shape.radial[k], shape.circumferential[k]);
            h.push(a * c - v * s);
            l.push(a * s + v * c);
        }
        Ok(Self {
            alpha: shape.alpha.clone(),
            h,
            l,
            w: shape.lateral.clone(),
        })
    }

    /// `U, V, W` at `alpha` (any real; periodic with period 2π).
    pub fn at(&self, alpha: f64) -> TreadDisplacement {
        let n = self.alpha.len();
        let start = self.alpha[0];
        let x = start + (alpha - start).rem_euclid(TAU);
        // Interval [k, k + 1]; past the last sample, wrap to the first one plus 2π.
        let k = self.alpha.partition_point(|&a| a <= x).saturating_sub(1);
        let (k1, a0, a1) = if k + 1 < n {
            (k + 1, self.alpha[k], self.alpha[k + 1])
        } else {
            (0, self.alpha[k], start + TAU)
        };
        let t = if a1 > a0 {
            ((x - a0) / (a1 - a0)).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let lerp = |f: &[f64]| f[k] + t * (f[k1] - f[k]);
        let (h, l, w) = (lerp(&self.h), lerp(&self.l), lerp(&self.w));
        let (s, c) = x.sin_cos();
        TreadDisplacement {
            radial: h * c + l * s - 1.0,
            circumferential: -h * s + l * c,
            lateral: w,
        }
    }
}

/// Whether `alpha` lies in the contact arc `[alpha1, alpha2]` (modulo 2π).
fn in_arc(alpha: f64, alpha1: f64, alpha2: f64) -> bool {
    let x = alpha1 + (alpha - alpha1).rem_euclid(TAU);
    x <= alpha2 + 1e-12
}

/// Builds the deformed sidewall surface of `state` for the tyre of `geometry` with the
/// kinematics `sidewall` (whose reading of (1.12) decides the second-order terms), with
/// `n_phi ≥ 3` columns around the circumference, an odd `n_psi ≥ 3` rows across the sidewall,
/// and the displacements multiplied by `scale` (finite, > 0) in
/// [`SurfaceMesh::positions`]. See the module docs for the frame.
///
/// This is [`deformed_sidewall_of`] with the steady state's tread shape, its contact edges
/// `(α1, α2)` and the centre height `r(1 − d2)`.
pub fn deformed_sidewall(
    geometry: &TorusGeometry,
    sidewall: &Sidewall,
    state: &SteadyState,
    n_phi: usize,
    n_psi: usize,
    scale: f64,
) -> Result<SurfaceMesh, MeshError> {
    let centre_height = geometry.tread_radius() * (1.0 - state.d2);
    deformed_sidewall_of(
        geometry,
        sidewall,
        &state.shape,
        (state.alpha1, state.alpha2),
        centre_height,
        n_phi,
        n_psi,
        scale,
    )
}

/// Checks the mesh inputs that do not depend on the state: the displacement scale `scale`
/// (finite, > 0), `n_phi` ≥ 3 meridians, an odd `n_psi` ≥ 3 parallels (a row on the tread line)
/// and at most [`MAX_POINTS`] points. [`deformed_sidewall_of`] checks them too; callers that
/// mesh after a long computation can check them first.
pub fn check_mesh_inputs(n_phi: usize, n_psi: usize, scale: f64) -> Result<(), MeshError> {
    let (min_scale, max_scale) = SCALE_RANGE;
    if !(scale.is_finite() && scale > 0.0) {
        return Err(MeshError::InvalidInput {
            field: "scale",
            value: scale,
            range: "finite, > 0".into(),
        });
    }
    if !(min_scale..=max_scale).contains(&scale) {
        return Err(MeshError::InvalidInput {
            field: "scale",
            value: scale,
            range: format!(
                "from {min_scale:e} to {max_scale:e} (outside it the drawing is the undeformed tyre \
                 or leaves the range of the output formats)"
            ),
        });
    }
    if n_phi < 3 {
        return Err(MeshError::InvalidInput {
            field: "n_phi",
            value: n_phi as f64,
            range: "at least 3".into(),
        });
    }
    if n_psi < 3 || n_psi % 2 == 0 {
        return Err(MeshError::InvalidInput {
            field: "n_psi",
            value: n_psi as f64,
            range: "odd (a row on the tread line ψ = 0), at least 3".into(),
        });
    }
    let points = n_phi as f64 * n_psi as f64;
    if points > MAX_POINTS as f64 {
        return Err(MeshError::InvalidInput {
            field: "n_phi × n_psi",
            value: points,
            range: format!(
                "at most {MAX_POINTS} points ({n_phi} × {n_psi} points would make a VTU file of \
                 about {:.3} GB; the limit is about {:.2} GB)",
                points * VTU_BYTES_PER_POINT / 1e9,
                MAX_POINTS as f64 * VTU_BYTES_PER_POINT / 1e9
            ),
        });
    }
    Ok(())
}

/// Builds the deformed sidewall surface of any tread shape: a steady state's, or a snapshot of
/// a simulation ([`tread_shape_from_nodes`]). The frame, layout and scale are those of the
/// module docs, with the wheel centre at height `centre_height` (m, finite, > 0; the `X3` of
/// the disc, `r(1 − d2)` in a steady state) above the ground.
///
/// * `shape`: the tread fields `U, V, W` against `α` (see [`TreadInterpolator::new`] for what
///   is accepted; only `alpha`, `radial`, `circumferential` and `lateral` are read).
/// * `contact`: the contact edges `(α1, α2)`, rad, which decide
///   [`SurfaceMesh::in_contact`]: finite with `α1 ≤ α2 ≤ α1 + 2π`, or both NaN for a wheel
///   without contact (no point in contact; the rig reports NaN edges then).
/// * `n_phi ≥ 3`, odd `n_psi ≥ 3`, `scale` finite and > 0, as for [`deformed_sidewall`].
///
/// Errors name the offending input (`scale`, `n_phi`, `n_psi`, `centre_height`, `alpha1`,
/// `alpha2`) or say why `shape` cannot be interpolated.
// The inputs are the independent quantities a mesh is made of; a struct for them would only
// rename them.
#[allow(clippy::too_many_arguments)]
pub fn deformed_sidewall_of(
    geometry: &TorusGeometry,
    sidewall: &Sidewall,
    shape: &TreadShape,
    contact: (f64, f64),
    centre_height: f64,
    n_phi: usize,
    n_psi: usize,
    scale: f64,
) -> Result<SurfaceMesh, MeshError> {
    check_mesh_inputs(n_phi, n_psi, scale)?;
    if !(centre_height.is_finite() && centre_height > 0.0) {
        return Err(MeshError::InvalidInput {
            field: "centre_height",
            value: centre_height,
            range: "finite, > 0 (m)".into(),
        });
    }
    let (alpha1, alpha2) = contact;
    let has_contact = !(alpha1.is_nan() && alpha2.is_nan());
    if has_contact {
        if !alpha1.is_finite() {
            return Err(MeshError::InvalidInput {
                field: "alpha1",
                value: alpha1,
                range: "finite (rad), or α1 and α2 both NaN for no contact".into(),
            });
        }
        if !(alpha2.is_finite() && alpha2 >= alpha1 && alpha2 - alpha1 <= TAU) {
            return Err(MeshError::InvalidInput {
                field: "alpha2",
                value: alpha2,
                range: "finite (rad), α1 ≤ α2 ≤ α1 + 2π".into(),
            });
        }
    }
    let tread = TreadInterpolator::new(shape)?;
    let psi0 = sidewall.bead_half_angle();
    let half = (n_psi / 2) as f64;
    let psi: Vec<f64> = (0..n_psi)
        .map(|j| {
            // Exactly −ψ0, 0 and ψ0 at the ends and the middle.
            let k = j as f64 - half;
            psi0 * k / half
        })
        .collect();
    let alpha: Vec<f64> = (0..n_phi)
        .map(|i| PI * (2.0 * i as f64 - n_phi as f64) / n_phi as f64)
        .collect();
    let lift = |p: [f64; 3]| [p[0], p[1], p[2] + centre_height];

    let n = n_phi * n_psi;
    let mut positions = Vec::with_capacity(n);
    let mut undeformed = Vec::with_capacity(n);
    let mut magnitude = Vec::with_capacity(n);
    let mut in_contact = Vec::with_capacity(n);
    for &al in &alpha {
        let phi = al + 0.5 * PI;
        let t = tread.at(al);
        let contact = has_contact && in_arc(al, alpha1, alpha2);
        for &ps in &psi {
            let p0 = lift(point_from_displacement(
                geometry,
                phi,
                ps,
                SidewallDisplacement::default(),
            ));
            let p1 = lift(point_from_displacement(
                geometry,
                phi,
                ps,
                sidewall.displacement(ps, t),
            ));
            let d = sub(p1, p0);
            positions.push([
                p0[0] + scale * d[0],
                p0[1] + scale * d[1],
                p0[2] + scale * d[2],
            ]);
            undeformed.push(p0);
            magnitude.push(dot(d, d).sqrt());
            in_contact.push(contact);
        }
    }

    let largest = magnitude.iter().fold(0.0_f64, |m, &x| m.max(x));
    let drawn_limit = MAX_DRAWN_DISPLACEMENT * geometry.tread_radius();
    let drawn = scale * largest;
    if drawn.is_nan() || drawn > drawn_limit {
        return Err(MeshError::InvalidInput {
            field: "scale",
            value: scale,
            range: format!(
                "at most {:.4e} for this state: its largest displacement {largest:.4e} m would be \
                 drawn as {:.4e} m, more than {MAX_DRAWN_DISPLACEMENT} tread radii ({drawn_limit:.4} m)",
                drawn_limit / largest,
                drawn
            ),
        });
    }

    let mut triangles = Vec::with_capacity(2 * n_phi * (n_psi - 1));
    let idx = |i: usize, j: usize| (i * n_psi + j) as u32;
    for i in 0..n_phi {
        let next = (i + 1) % n_phi;
        for j in 0..n_psi - 1 {
            // ∂R/∂φ × ∂R/∂ψ points along η1 (out of the tube).
            triangles.push([idx(i, j), idx(next, j), idx(next, j + 1)]);
            triangles.push([idx(i, j), idx(next, j + 1), idx(i, j + 1)]);
        }
    }

    Ok(SurfaceMesh {
        positions,
        undeformed,
        displacement_magnitude: magnitude,
        in_contact,
        triangles,
        n_phi,
        n_psi,
        alpha,
        psi,
        scale,
        centre_height,
    })
}

/// The tread shape of one instant of a simulation, from its node samples (D5.1): node `j` at
/// material angle `φ_j` (rad) has the relative displacements `u_j, v_j, w_j` (radial,
/// circumferential, lateral, / r) and, with the disc's spin angle `θ = spin` (rad), sits at
///
/// `α_j = φ_j + θ − π/2` (D3.1: `α = φ + Ωt − π/2`, with `θ` in place of `Ωt`),
///
/// `α = 0` at the bottom of the wheel. The samples are wrapped into one revolution
/// `(−π, π]` (the convention of the rig's contact edges, `dynamics::RigSim`) and sorted by
/// `α`; [`TreadInterpolator`] joins the last one to the first across `α = ±π`.
///
/// The result fills only what node samples determine: `alpha`, `radial` (`u`),
/// `circumferential` (`v`) and `lateral` (`w`). `in_contact` is `false` and `tension` is `None`
/// at every sample: which nodes are stuck, and the tension, are not part of the samples (the
/// contact of a mesh is given to [`deformed_sidewall_of`] by its edges).
///
/// Errors: fewer than 2 nodes (`phi`), `u, v, w` not as long as `phi`
/// ([`MeshError::LengthMismatch`]), a value that is not finite (the field `phi`, `spin`, `u`,
/// `v` or `w` is named), or two nodes at the same `α` modulo 2π (`phi`).
pub fn tread_shape_from_nodes(
    phi: &[f64],
    spin: f64,
    u: &[f64],
    v: &[f64],
    w: &[f64],
) -> Result<TreadShape, MeshError> {
    let n = phi.len();
    if n < 2 {
        return Err(MeshError::InvalidInput {
            field: "phi",
            value: n as f64,
            range: "at least 2 nodes".into(),
        });
    }
    for (field, values) in [("u", u), ("v", v), ("w", w)] {
        if values.len() != n {
            return Err(MeshError::LengthMismatch {
                field,
                expected: n,
                got: values.len(),
            });
        }
    }
    if !spin.is_finite() {
        return Err(MeshError::InvalidInput {
            field: "spin",
            value: spin,
            range: "finite (rad)".into(),
        });
    }
    for (field, values) in [("phi", phi), ("u", u), ("v", v), ("w", w)] {
        if let Some(&bad) = values.iter().find(|x| !x.is_finite()) {
            return Err(MeshError::InvalidInput {
                field,
                value: bad,
                range: "finite".into(),
            });
        }
    }
    let mut order: Vec<(f64, usize)> = phi
        .iter()
        .enumerate()
        .map(|(j, &p)| (wrap_angle(p + spin - 0.5 * PI), j))
        .collect();
    order.sort_by(|a, b| a.0.total_cmp(&b.0));
    // All α lie in (−π, π], so only neighbours after sorting can coincide.
    if let Some(p) = order.windows(2).find(|p| p[1].0 <= p[0].0) {
        return Err(MeshError::InvalidInput {
            field: "phi",
            value: phi[p[1].1],
            range: "nodes at distinct angles modulo 2π".into(),
        });
    }
    let pick = |f: &[f64]| order.iter().map(|&(_, j)| f[j]).collect::<Vec<f64>>();
    Ok(TreadShape {
        alpha: order.iter().map(|&(a, _)| a).collect(),
        radial: pick(u),
        circumferential: pick(v),
        lateral: pick(w),
        in_contact: vec![false; n],
        tension: vec![None; n],
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::steady::{solve, OperatingPoint, RollingTyre, SteadyMethod};
    use crate::{Reading, Tyre};

    struct Case {
        tyre: Tyre,
        sidewall: Sidewall,
        state: SteadyState,
    }

    fn case(point: OperatingPoint) -> Case {
        let tyre = Tyre::preset("passenger").unwrap();
        let sidewall = Sidewall::new(tyre.geometry(), Reading::Consistent);
        let rolling = RollingTyre::new(&tyre, Reading::Consistent);
        let state = solve(&rolling, &point, SteadyMethod::Exact).unwrap();
        Case {
            tyre,
            sidewall,
            state,
        }
    }

    fn straight() -> Case {
        case(OperatingPoint::straight(300.0, 2f64.to_radians()))
    }

    fn mesh(c: &Case, n_phi: usize, n_psi: usize, scale: f64) -> SurfaceMesh {
        deformed_sidewall(
            c.tyre.geometry(),
            &c.sidewall,
            &c.state,
            n_phi,
            n_psi,
            scale,
        )
        .unwrap()
    }

    #[test]
    fn counts_and_layout() {
        let c = straight();
        let m = mesh(&c, 120, 21, 1.0);
        assert_eq!(m.positions.len(), 120 * 21);
        assert_eq!(m.undeformed.len(), 120 * 21);
        assert_eq!(m.displacement_magnitude.len(), 120 * 21);
        assert_eq!(m.in_contact.len(), 120 * 21);
        assert_eq!(m.triangles.len(), 2 * 120 * 20);
        assert!(m
            .triangles
            .iter()
            .flatten()
            .all(|&k| (k as usize) < m.positions.len()));
        // Every interior edge is shared by exactly two triangles, in opposite directions
        // (consistently oriented); the bead circles are the only boundary.
        let mut edges = std::collections::HashMap::new();
        for t in &m.triangles {
            for e in 0..3 {
                *edges.entry((t[e], t[(e + 1) % 3])).or_insert(0) += 1;
            }
        }
        let mut boundary = 0;
        for (&(a, b), &count) in &edges {
            assert_eq!(count, 1, "edge {a}→{b} used twice in one direction");
            if !edges.contains_key(&(b, a)) {
                boundary += 1;
            }
        }
        assert_eq!(boundary, 2 * 120);
        assert_eq!(m.psi[m.tread_row()], 0.0);
        let psi0 = c.tyre.geometry().bead_half_angle();
        assert_eq!(m.psi[0], -psi0);
        assert_eq!(m.psi[20], psi0);
        assert_eq!(m.alpha[60], 0.0);
    }

    #[test]
    fn rejects_bad_inputs_naming_the_field() {
        let c = straight();
        let g = c.tyre.geometry();
        for (n_phi, n_psi, scale, field) in [
            (36, 21, 0.0, "scale"),
            (36, 21, -1.0, "scale"),
            (36, 21, f64::NAN, "scale"),
            (36, 21, f64::INFINITY, "scale"),
            (2, 21, 1.0, "n_phi"),
            (36, 20, 1.0, "n_psi"),
            (36, 1, 1.0, "n_psi"),
        ] {
            let e = deformed_sidewall(g, &c.sidewall, &c.state, n_phi, n_psi, scale).unwrap_err();
            assert!(
                matches!(e, MeshError::InvalidInput { field: f, .. } if f == field),
                "{e}"
            );
            assert!(e.to_string().starts_with(field), "{e}");
        }
    }

    #[test]
    fn undeformed_mesh_is_the_torus_section() {
        let c = straight();
        let g = c.tyre.geometry();
        let (a, b) = (g.torus_radius(), g.tube_radius());
        let m = mesh(&c, 90, 31, 3.0);
        for i in 0..m.n_phi {
            for j in 0..m.n_psi {
                let p = m.undeformed[m.index(i, j)];
                let (x, y, z) = (p[0], p[1], p[2] - m.centre_height);
                let rho = x.hypot(z);
                assert!(((rho - a).hypot(y) - b).abs() < 1e-12);
                assert!(((y).atan2(rho - a) - m.psi[j]).abs() < 1e-12);
                // φ = α + π/2: the point's direction in the wheel plane is e_x(φ).
                let phi = m.alpha[i] + 0.5 * PI;
                assert!((x - rho * phi.cos()).abs() < 1e-12);
                assert!((z + rho * phi.sin()).abs() < 1e-12);
            }
        }
        // The bottom of the undeformed tread line dips r d2 into the ground.
        let bottom = m.undeformed[m.index(45, m.tread_row())];
        assert!((bottom[2] + g.tread_radius() * c.state.d2).abs() < 1e-12);
    }

    #[test]
    fn outward_orientation_and_volume() {
        let c = straight();
        let g = c.tyre.geometry();
        let m = mesh(&c, 360, 61, 1.0);
        let v0 = m.enclosed_volume(&m.undeformed);
        let exact = g.enclosed_volume();
        assert!(v0 > 0.0);
        assert!((v0 / exact - 1.0).abs() < 2e-3, "{v0} vs {exact}");
        let v = m.enclosed_volume(&m.positions);
        assert!(v > 0.0);
        assert!((v / v0 - 1.0).abs() < 0.05, "{v} vs {v0}");
        // Vertex normals of the undeformed surface are η1.
        let normals = m.vertex_normals(&m.undeformed);
        for i in [0, 100, 200] {
            for j in [1, 30, 59] {
                let k = m.index(i, j);
                let phi = m.alpha[i] + 0.5 * PI;
                let (sp, cp) = m.psi[j].sin_cos();
                let eta1 = [cp * phi.cos(), sp, -cp * phi.sin()];
                assert!(dot(normals[k], eta1) > 0.999, "{:?} {eta1:?}", normals[k]);
            }
        }
    }

    #[test]
    fn contact_lies_on_the_ground() {
        let c = straight();
        let r = c.tyre.geometry().tread_radius();
        let m = mesh(&c, 720, 41, 1.0);
        let row = m.tread_row();
        let mut contact_columns = 0;
        for i in 0..m.n_phi {
            let k = m.index(i, row);
            if m.in_contact[k] {
                contact_columns += 1;
                assert!(m.positions[k][2].abs() < 1e-9 * r, "{}", m.positions[k][2]);
                assert!(m.alpha[i] >= c.state.alpha1 && m.alpha[i] <= c.state.alpha2);
            } else {
                assert!(m.positions[k][2] > 0.0);
            }
        }
        let expected = (c.state.alpha2 - c.state.alpha1) / (TAU / 720.0);
        assert!((contact_columns as f64 - expected).abs() <= 1.0);
        // The model's contact is a line: the sidewall next to the tread line is not held by
        // the ground and dips slightly below it in the contact (about 0.3 mm, 7% of the
        // deflection r d2, here), because the fibre slope f' has a kink at ψ = 0 (f''(0±) ≠ 0).
        let (lo, _) = SurfaceMesh::bounds(&m.positions);
        let deflection = r * c.state.d2;
        assert!(
            lo[2] < 0.0 && lo[2] > -0.1 * deflection,
            "{} vs {deflection}",
            lo[2]
        );
        let lowest = (0..m.positions.len())
            .min_by(|&p, &q| m.positions[p][2].total_cmp(&m.positions[q][2]))
            .unwrap();
        assert!(m.in_contact[lowest]);
        // At scale K the contact points are at (1 − K) z0.
        let k5 = mesh(&c, 720, 41, 5.0);
        for i in 0..m.n_phi {
            let k = m.index(i, row);
            if m.in_contact[k] {
                let z0 = m.undeformed[k][2];
                assert!((k5.positions[k][2] + 4.0 * z0).abs() < 1e-9 * r);
            }
        }
    }

    #[test]
    fn contact_lies_on_the_ground_on_a_circle() {
        let mut point = OperatingPoint::straight(500.0, 0.0);
        point.path_radius = Some(20.0);
        let c = case(point);
        let r = c.tyre.geometry().tread_radius();
        let m = mesh(&c, 360, 21, 1.0);
        let row = m.tread_row();
        let mut found = 0;
        for i in 0..m.n_phi {
            let k = m.index(i, row);
            if m.in_contact[k] {
                found += 1;
                assert!(m.positions[k][2].abs() < 1e-9 * r, "{}", m.positions[k][2]);
            }
        }
        assert!(found > 3);
    }

    #[test]
    fn scale_multiplies_the_displacement() {
        let c = straight();
        let m1 = mesh(&c, 60, 11, 1.0);
        let m7 = mesh(&c, 60, 11, 7.0);
        assert_eq!(m1.undeformed, m7.undeformed);
        assert_eq!(m1.displacement_magnitude, m7.displacement_magnitude);
        for k in 0..m1.positions.len() {
            for d in 0..3 {
                let expect = m1.undeformed[k][d] + 7.0 * (m1.positions[k][d] - m1.undeformed[k][d]);
                assert!((m7.positions[k][d] - expect).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn displacement_magnitude_range() {
        let c = straight();
        let g = c.tyre.geometry();
        let r = g.tread_radius();
        let m = mesh(&c, 360, 41, 1.0);
        // Beads do not move.
        for i in 0..m.n_phi {
            for j in [0, m.n_psi - 1] {
                assert!(m.displacement_magnitude[m.index(i, j)] < 1e-12);
            }
        }
        // The largest displacement is at least the centre's deflection r d2 (the bottom of the
        // tread is pushed up by it) and small against the tube radius.
        let max = m.max_displacement();
        let bottom = m.displacement_magnitude[m.index(180, m.tread_row())];
        assert!(bottom >= r * c.state.d2 * (1.0 - 1e-9), "{bottom}");
        assert!(max >= bottom && max < 0.5 * g.tube_radius(), "{max}");
        // True-scale magnitude equals the distance between the two meshes at scale 1.
        for k in (0..m.positions.len()).step_by(97) {
            let d = sub(m.positions[k], m.undeformed[k]);
            assert!((dot(d, d).sqrt() - m.displacement_magnitude[k]).abs() < 1e-15);
        }
    }

    #[test]
    fn interpolation_reproduces_the_samples() {
        let c = straight();
        let interp = TreadInterpolator::new(&c.state.shape).unwrap();
        let s = &c.state.shape;
        for k in (0..s.alpha.len()).step_by(7) {
            let t = interp.at(s.alpha[k] + TAU);
            assert!((t.radial - s.radial[k]).abs() < 1e-12);
            assert!((t.circumferential - s.circumferential[k]).abs() < 1e-12);
            assert!((t.lateral - s.lateral[k]).abs() < 1e-12);
        }
        let bad = TreadShape::default();
        assert!(matches!(
            TreadInterpolator::new(&bad),
            Err(MeshError::InvalidShape { .. })
        ));
    }

    /// The steady tread sampled at `n` material nodes `φ_j = j·2π/n` of a disc turned by
    /// `spin`, as a simulation would report them: `(φ, u, v, w)`.
    fn node_samples(shape: &TreadShape, n: usize, spin: f64) -> [Vec<f64>; 4] {
        let interp = TreadInterpolator::new(shape).unwrap();
        let phi: Vec<f64> = (0..n).map(|j| TAU * j as f64 / n as f64).collect();
        let t: Vec<TreadDisplacement> =
            phi.iter().map(|p| interp.at(p + spin - 0.5 * PI)).collect();
        [
            phi,
            t.iter().map(|d| d.radial).collect(),
            t.iter().map(|d| d.circumferential).collect(),
            t.iter().map(|d| d.lateral).collect(),
        ]
    }

    fn mesh_of(c: &Case, shape: &TreadShape, n_phi: usize, n_psi: usize) -> SurfaceMesh {
        let g = c.tyre.geometry();
        deformed_sidewall_of(
            g,
            &c.sidewall,
            shape,
            (c.state.alpha1, c.state.alpha2),
            g.tread_radius() * (1.0 - c.state.d2),
            n_phi,
            n_psi,
            1.0,
        )
        .unwrap()
    }

    fn max_distance(a: &[[f64; 3]], b: &[[f64; 3]]) -> f64 {
        a.iter()
            .zip(b)
            .map(|(p, q)| dot(sub(*p, *q), sub(*p, *q)).sqrt())
            .fold(0.0, f64::max)
    }

    /// The mesh of a steady state against an expected mesh built here from the formulas:
    /// the surface (1.1), `R = a e_x(φ) + b[(1 + u1) η1 + u2 η2 + u3 η3]` with
    /// `e_x = (cos φ, 0, −sin φ)`, `η1 = cos ψ e_x + sin ψ e_y`, `η2 = −sin ψ e_x + cos ψ e_y`,
    /// `η3 = (sin φ, 0, cos φ)`; the first-order field (1.9), (1.10) written out,
    /// `f = (r/b)/Δ [Δ1 + (1 − cos ψ0)ψ − Δ1 cos ψ + Δ2 sin ψ]` (odd),
    /// `g = (r/b)/Δ [−Δ2 − sin ψ0 ψ + (cos ψ0 − 1) cos ψ + sin ψ0 sin ψ]` (even) on ψ ≥ 0, with
    /// `Δ = ψ0 sin ψ0 − 2 + 2 cos ψ0`, `Δ1 = ψ0 cos ψ0 − sin ψ0`, `Δ2 = 1 − cos ψ0 − ψ0 sin ψ0`,
    /// `u1 = −u f' − w g'`, `u2 = u f + w g`, `u3 = −v (1 − |ψ|/ψ0) r/b`; plus the second-order
    /// corrections `z1`, `z2` (D1.6, D1.6b; checked against the volume in
    /// tests/second_order_potential.rs). The tread fields at each column come from
    /// [`TreadInterpolator`] (checked against the samples in
    /// `interpolation_reproduces_the_samples`); the frame (lifted by `r(1 − d2)`), the layout
    /// and the scale are those of the module docs.
    #[test]
    fn deformed_sidewall_is_the_surface_formula_of_the_steady_shape() {
        let c = straight();
        let g = c.tyre.geometry();
        let (n_phi, n_psi, scale) = (90, 11, 3.0);
        let m = mesh(&c, n_phi, n_psi, scale);
        let (a, b, psi0) = (g.torus_radius(), g.tube_radius(), g.bead_half_angle());
        let rb = (a + b) / b;
        let (s0, c0) = psi0.sin_cos();
        let delta = psi0 * s0 - 2.0 + 2.0 * c0;
        let delta1 = psi0 * c0 - s0;
        let delta2 = 1.0 - c0 - psi0 * s0;
        let k = rb / delta;
        // f, f', g, g' on the whole fibre from the right half and the parities (E1.1).
        let f = |p: f64| {
            let q = p.abs();
            p.signum() * k * (delta1 + (1.0 - c0) * q - delta1 * q.cos() + delta2 * q.sin())
        };
        let df = |p: f64| {
            let q = p.abs();
            k * ((1.0 - c0) + delta1 * q.sin() + delta2 * q.cos())
        };
        let gf = |p: f64| {
            let q = p.abs();
            k * (-delta2 - s0 * q + (c0 - 1.0) * q.cos() + s0 * q.sin())
        };
        let dg = |p: f64| {
            let q = p.abs();
            p.signum() * k * (-s0 - (c0 - 1.0) * q.sin() + s0 * q.cos())
        };
        let surface = |phi: f64, psi: f64, [u1, u2, u3]: [f64; 3]| {
            let (sf, cf) = phi.sin_cos();
            let (sp, cp) = psi.sin_cos();
            let ex = [cf, 0.0, -sf];
            let ey = [0.0, 1.0, 0.0];
            let eta1 = [cp * ex[0] + sp * ey[0], cp * ex[1] + sp * ey[1], cp * ex[2]];
            let eta2 = [-sp * ex[0], cp * ey[1], -sp * ex[2]];
            let eta3 = [sf, 0.0, cf];
            let mut r = [0.0; 3];
            for i in 0..3 {
                r[i] = a * ex[i] + b * ((1.0 + u1) * eta1[i] + u2 * eta2[i] + u3 * eta3[i]);
            }
            r[2] += g.tread_radius() * (1.0 - c.state.d2);
            r
        };
        let tread = TreadInterpolator::new(&c.state.shape).unwrap();
        let (alpha1, alpha2) = (c.state.alpha1, c.state.alpha2);
        let mut worst: f64 = 0.0;
        let mut largest: f64 = 0.0;
        for i in 0..n_phi {
            let alpha = -PI + TAU * i as f64 / n_phi as f64;
            let phi = alpha + 0.5 * PI;
            let t = tread.at(alpha);
            let (u, v, w) = (t.radial, t.circumferential, t.lateral);
            let contact = (alpha1..=alpha2).contains(&alpha);
            for j in 0..n_psi {
                let psi = psi0 * (2.0 * j as f64 / (n_psi - 1) as f64 - 1.0);
                let u1 = -u * df(psi) - w * dg(psi) + c.sidewall.normal_correction(psi, t);
                let u2 = u * f(psi) + w * gf(psi) + c.sidewall.meridional_correction(psi, t);
                let u3 = -v * (1.0 - psi.abs() / psi0) * rb;
                let p0 = surface(phi, psi, [0.0; 3]);
                let p1 = surface(phi, psi, [u1, u2, u3]);
                let want: Vec<f64> = (0..3).map(|x| p0[x] + scale * (p1[x] - p0[x])).collect();
                let idx = m.index(i, j);
                for x in 0..3 {
                    worst = worst.max((m.positions[idx][x] - want[x]).abs());
                    worst = worst.max((m.undeformed[idx][x] - p0[x]).abs());
                    largest = largest.max((p1[x] - p0[x]).abs());
                }
                let d = [p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]];
                let magnitude = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
                assert!((m.displacement_magnitude[idx] - magnitude).abs() < 1e-12);
                assert_eq!(m.in_contact[idx], contact, "column {i}");
            }
        }
        // Round-off of different orders of the same sums on coordinates of 0.3 m; the
        // displacements themselves are millimetres.
        assert!(worst < 1e-12, "largest difference {worst} m");
        assert!(largest > 1e-3, "largest displacement {largest} m");
        assert_eq!(m.centre_height, g.tread_radius() * (1.0 - c.state.d2));
    }

    #[test]
    fn nodes_on_the_mesh_columns_round_trip_to_the_steady_mesh() {
        // With θ = 3π/2 the nodes φ_j = jh sit at α_j = jh + π ≡ −π + jh, exactly the mesh
        // columns: the node samples are the steady interpolant at the columns, so the mesh of
        // the rebuilt shape is the steady mesh up to round-off (a few ulp of r; 1e-12 m).
        let c = straight();
        let n_phi = 120;
        let [phi, u, v, w] = node_samples(&c.state.shape, n_phi, 1.5 * PI);
        let shape = tread_shape_from_nodes(&phi, 1.5 * PI, &u, &v, &w).unwrap();
        assert_eq!(shape.alpha.len(), n_phi);
        assert!(shape.alpha.windows(2).all(|p| p[0] < p[1]));
        assert!(shape.alpha[0] > -PI && shape.alpha[n_phi - 1] <= PI);
        assert!(shape.in_contact.iter().all(|&b| !b));
        assert!(shape.tension.iter().all(Option::is_none));
        let steady = mesh(&c, n_phi, 21, 1.0);
        let rebuilt = mesh_of(&c, &shape, n_phi, 21);
        assert_eq!(rebuilt.in_contact, steady.in_contact);
        assert_eq!(rebuilt.undeformed, steady.undeformed);
        assert!(rebuilt.centre_height == steady.centre_height);
        let d = max_distance(&rebuilt.positions, &steady.positions);
        assert!(d < 1e-12, "{d} m");
    }

    #[test]
    fn nodes_at_any_spin_round_trip_within_the_interpolation_error() {
        // At a generic spin the nodes fall between the steady samples and between the mesh
        // columns, so the rebuilt shape is a piecewise-linear interpolant (node spacing h) of
        // the steady interpolant, itself piecewise linear in H, L, W. Where a node interval
        // holds no steady sample the two agree; where it holds one (a kink with slope jump J;
        // never two, since h is below the steady spacing) the error is t(1 − t)·h·J ≤ h·J/4.
        // With J the largest slope jump of H, L, W over the steady samples, the tread fields at
        // the mesh columns agree within √2·h·J/4 for (U, V) (a rotation of (H, L)) and h·J/4
        // for W.
        let c = straight();
        let r = c.tyre.geometry().tread_radius();
        let (n_nodes, n_phi, spin) = (1024, 360, 0.37);
        let [phi, u, v, w] = node_samples(&c.state.shape, n_nodes, spin);
        // A simulation's nodes need not come sorted: reverse them.
        let rev = |x: &[f64]| x.iter().rev().copied().collect::<Vec<f64>>();
        let shape = tread_shape_from_nodes(&rev(&phi), spin, &rev(&u), &rev(&v), &rev(&w)).unwrap();
        let sorted = tread_shape_from_nodes(&phi, spin, &u, &v, &w).unwrap();
        assert_eq!(shape, sorted);

        let steady = TreadInterpolator::new(&c.state.shape).unwrap();
        let rebuilt = TreadInterpolator::new(&shape).unwrap();
        // Steady intervals of positive length (the steady shape repeats its first sample at
        // α1 + 2π), cyclically: (start index, end index, length).
        let a = &steady.alpha;
        let intervals: Vec<(usize, usize, f64)> = (0..a.len())
            .filter_map(|k| {
                let k1 = (k + 1) % a.len();
                let da = if k1 == 0 {
                    a[0] + TAU - a[k]
                } else {
                    a[k1] - a[k]
                };
                (da > 0.0).then_some((k, k1, da))
            })
            .collect();
        let h = TAU / n_nodes as f64;
        let spacing = intervals.iter().map(|i| i.2).fold(f64::INFINITY, f64::min);
        assert!(h < spacing, "{h} vs {spacing}");
        let jump = |f: &[f64]| {
            let slopes: Vec<f64> = intervals
                .iter()
                .map(|&(k, k1, da)| (f[k1] - f[k]) / da)
                .collect();
            (0..slopes.len())
                .map(|i| (slopes[(i + 1) % slopes.len()] - slopes[i]).abs())
                .fold(0.0, f64::max)
        };
        let (j_hl, j_w) = (jump(&steady.h).max(jump(&steady.l)), jump(&steady.w));
        let (mut err_uv, mut err_w) = (0.0f64, 0.0f64);
        let mut err = Vec::with_capacity(n_phi);
        for i in 0..n_phi {
            let al = -PI + TAU * i as f64 / n_phi as f64;
            let (p, q) = (steady.at(al), rebuilt.at(al));
            let (du, dv, dw) = (
                p.radial - q.radial,
                p.circumferential - q.circumferential,
                p.lateral - q.lateral,
            );
            err_uv = err_uv.max(du.hypot(dv));
            err_w = err_w.max(dw.abs());
            err.push(du.hypot(dv).hypot(dw));
        }
        // 1e-15: round-off of fields of order one.
        assert!(
            err_uv <= 2f64.sqrt() * h * j_hl / 4.0 + 1e-15,
            "{err_uv} vs J = {j_hl}"
        );
        assert!(err_w <= h * j_w / 4.0 + 1e-15, "{err_w} vs J = {j_w}");
        assert!(err_uv > 0.0, "the test should interpolate");

        // The meshes. The tread line ψ = 0 is the tread, R = X + r[(1 + U)η1 + Wη2 − Vη3]
        // (D3.1), so its points differ by exactly r·|Δ(U, V, W)| of their column; the sidewall
        // points follow the tread and differ by less (bead at rest; measured: at most
        // 69 % of the tread line's largest difference, here).
        let a = mesh(&c, n_phi, 21, 1.0);
        let b = mesh_of(&c, &shape, n_phi, 21);
        let row = b.tread_row();
        let dist = |k: usize| {
            let d = sub(a.positions[k], b.positions[k]);
            dot(d, d).sqrt()
        };
        for (i, e) in err.iter().enumerate() {
            let d = dist(b.index(i, row));
            assert!(
                (d - r * e).abs() <= 1e-9 * r * e + 1e-15,
                "column {i}: {d} vs {}",
                r * e
            );
        }
        let tread_max = r * err.iter().copied().fold(0.0, f64::max);
        let sidewall_max = (0..b.positions.len())
            .filter(|k| k % b.n_psi != row)
            .map(dist)
            .fold(0.0, f64::max);
        assert!(sidewall_max <= tread_max, "{sidewall_max} vs {tread_max}");
        assert!(max_distance(&a.positions, &b.positions) <= tread_max * (1.0 + 1e-9));
        // The contact is flat in both (H = 1 − d2 on every node in it, D3.3): at true scale the
        // tread line is on the ground at every contact column at least one node spacing inside
        // the edges.
        let mut inside = 0;
        for i in 0..n_phi {
            let al = b.alpha[i];
            if al > c.state.alpha1 + h && al < c.state.alpha2 - h {
                inside += 1;
                let z = b.positions[b.index(i, row)][2];
                assert!(z.abs() < 1e-9 * r, "α = {al}: z = {z}");
            }
        }
        assert!(inside >= 3, "{inside}");
    }

    #[test]
    fn node_samples_are_validated_naming_the_field() {
        let phi = [0.0, 1.0, 2.0, 3.0];
        let ok = [0.0; 4];
        let nan = [0.0, f64::NAN, 0.0, 0.0];
        let field_of = |e: MeshError| match e {
            MeshError::InvalidInput { field, .. } | MeshError::LengthMismatch { field, .. } => {
                field
            }
            other => panic!("{other}"),
        };
        let e = tread_shape_from_nodes(&phi, 0.0, &ok, &ok[..3], &ok).unwrap_err();
        assert!(
            matches!(
                e,
                MeshError::LengthMismatch {
                    field: "v",
                    expected: 4,
                    got: 3
                }
            ),
            "{e}"
        );
        assert!(e.to_string().starts_with("v has 3 samples"), "{e}");
        for (phi, spin, u, v, w, field) in [
            (&phi[..1], 0.0, &ok[..1], &ok[..1], &ok[..1], "phi"),
            (&phi[..], 0.0, &ok[..], &ok[..], &ok[..2], "w"),
            (&phi[..], f64::NAN, &ok[..], &ok[..], &ok[..], "spin"),
            (&nan[..], 0.0, &ok[..], &ok[..], &ok[..], "phi"),
            (&phi[..], 0.0, &nan[..], &ok[..], &ok[..], "u"),
            (&phi[..], 0.0, &ok[..], &nan[..], &ok[..], "v"),
            (&phi[..], 0.0, &ok[..], &ok[..], &nan[..], "w"),
            // φ = 0 and 2π are the same node.
            (
                &[0.0, 1.0, TAU][..],
                0.0,
                &ok[..3],
                &ok[..3],
                &ok[..3],
                "phi",
            ),
        ] {
            let e = tread_shape_from_nodes(phi, spin, u, v, w).unwrap_err();
            assert!(e.to_string().starts_with(field), "{e}");
            assert_eq!(field_of(e), field);
        }
    }

    #[test]
    fn mesh_of_a_shape_validates_contact_and_centre_height() {
        let c = straight();
        let g = c.tyre.geometry();
        let x3 = g.tread_radius() * (1.0 - c.state.d2);
        let (a1, a2) = (c.state.alpha1, c.state.alpha2);
        let build = |contact, height| {
            deformed_sidewall_of(g, &c.sidewall, &c.state.shape, contact, height, 36, 5, 1.0)
        };
        for (contact, height, field) in [
            ((a1, a2), 0.0, "centre_height"),
            ((a1, a2), f64::NAN, "centre_height"),
            ((f64::NAN, a2), x3, "alpha1"),
            ((a1, f64::NAN), x3, "alpha2"),
            ((a2, a1), x3, "alpha2"),
            ((a1, a1 + 7.0), x3, "alpha2"),
        ] {
            let e = build(contact, height).unwrap_err();
            assert!(
                matches!(e, MeshError::InvalidInput { field: f, .. } if f == field),
                "{e}"
            );
        }
        // Both edges NaN: no contact (the rig's edges of a wheel in the air).
        let m = build((f64::NAN, f64::NAN), x3).unwrap();
        assert!(m.in_contact.iter().all(|&b| !b));
        assert!(build((a1, a2), x3).unwrap().in_contact.iter().any(|&b| b));
        // A shape that cannot be interpolated.
        let e = deformed_sidewall_of(
            g,
            &c.sidewall,
            &TreadShape::default(),
            (a1, a2),
            x3,
            36,
            5,
            1.0,
        )
        .unwrap_err();
        assert!(matches!(e, MeshError::InvalidShape { .. }), "{e}");
    }

    /// Regression (issue 15): `--scale 1e300` wrote a glTF whose f32 positions were infinite,
    /// and a scale within the range can still draw the tyre kilometres away; both are refused,
    /// the second with the largest scale this state allows.
    #[test]
    fn scales_whose_drawing_is_not_the_tyre_are_rejected() {
        let c = straight();
        let g = c.tyre.geometry();
        for scale in [1e300, 1e7, 1e-7, 1e-300] {
            let e = check_mesh_inputs(36, 5, scale).unwrap_err();
            assert!(
                matches!(e, MeshError::InvalidInput { field: "scale", .. }),
                "{e}"
            );
        }
        // The largest displacement of this state is a few mm: ×1e5 draws it hundreds of metres out.
        let e = deformed_sidewall(g, &c.sidewall, &c.state, 36, 5, 1e5).unwrap_err();
        let text = e.to_string();
        assert!(
            text.starts_with("scale = 100000 is not valid: at most "),
            "{text}"
        );
        assert!(text.contains("tread radii"), "{text}");
        let ok = mesh(&c, 36, 5, 500.0);
        let drawn = ok
            .positions
            .iter()
            .zip(&ok.undeformed)
            .map(|(p, q)| dot(sub(*p, *q), sub(*p, *q)).sqrt())
            .fold(0.0_f64, f64::max);
        assert!(drawn <= MAX_DRAWN_DISPLACEMENT * g.tread_radius());
    }

    /// Regression (issue 15): 4 000 000 × 5 points (just under the old cap of 2e7) exhausted the
    /// machine before writing anything; the cap is now from the output size, which the message
    /// estimates.
    #[test]
    fn meshes_beyond_the_output_budget_are_rejected_with_the_estimate() {
        let e = check_mesh_inputs(4_000_000, 5, 5.0).unwrap_err();
        let text = e.to_string();
        assert!(
            matches!(
                e,
                MeshError::InvalidInput {
                    field: "n_phi × n_psi",
                    ..
                }
            ),
            "{text}"
        );
        assert!(text.contains("about 3.400 GB"), "{text}");
        assert!(check_mesh_inputs(usize::MAX, 3, 5.0).is_err());
        assert!(check_mesh_inputs(200_000, 9, 5.0).is_ok());
    }
}
