//! The p-k flutter method on the tabulated generalized aerodynamic forces Q(k) (MSC Nastran's
//! PK method), independent of any rational function approximation.
//!
//! Equation of motion with the GAF convention F_aero = q Q(k) ζ, time dependence e^{λt},
//! λ = (U/b) p, p = γk + ik (so that g = 2γ for light damping):
//!
//! [ λ² M + λ C + K − q Q(k) ] ζ = 0,  k = b·Im λ / U,  q = ρU²/2.
//!
//! Following Nastran's PK, Q = Q_R + i Q_I is split so that the aerodynamic stiffness is Q_R
//! and the aerodynamic damping is Q_I/k multiplying p (i.e. i k ↦ p in the imaginary part):
//! [ λ² M + λ (C − q (b/U) Q_I(k)/k) + (K − q Q_R(k)) ] ζ = 0,
//! a real quadratic eigenproblem solved as the 2n × 2n first-order system
//! A = [0 I; −M⁻¹K̃ −M⁻¹C̃]. For every branch, k is iterated to consistency with the chosen
//! root (k ← b·Im λ/U); the root is the one matching the branch's previous eigenvector and
//! eigenvalue (not the j-th by frequency). Q(k) comes from a cubic spline of the table
//! ([`crate::GafInterpolant`]). Damping reported as g = 2 Re λ / |λ|, the same as the
//! state-space method (Nastran's 2 Re λ / Im λ with [`crate::DampingConvention::Nastran`]).
//! Divergence: sign change of det(K − q Q_R(0)).
//!
//! Reference: Rodden & Johnson, *MSC Nastran Aeroelastic Analysis User's Guide* (1994),
//! §2.6 (PK method); Hassig, "An approximate true damping solution of the flutter equation by
//! determinant iteration", J. Aircraft 8 (1971).

use crate::error::{AnalysisError, Result, check_increasing, check_positive};
use crate::flight::FlightSchedule;
use crate::flutter::{BranchPoint, FlutterAnalysis, FlutterCrossing, FlutterMethod};
use crate::gaf_interp::GafInterpolant;
use crate::roots::{bisect_switch, brent};
use crate::tracking::{
    BranchState, Candidate, ModeLabels, candidates, cost, damping_g, determinant_sign,
    modal_assurance, onset_brackets, reference_scale,
};
use asefin_core::flight::FlightCondition;
use asefin_core::linalg::{self, Lu};
use asefin_core::{Mat, c64};

/// Absolute lower bound of the reduced frequency at which Q(k) is evaluated [-].
pub const PK_REDUCED_FREQUENCY_FLOOR: f64 = 1e-6;

/// A p-k flutter problem: modal structure (hinge held) and the GAF table of one Mach number.
#[derive(Debug, Clone)]
pub struct PkProblem {
    /// Generalized mass M (n × n) [kg·m² per modal unit²].
    pub mass: Mat<f64>,
    /// Generalized structural damping C (n × n) [N·m·s].
    pub damping: Mat<f64>,
    /// Generalized stiffness K (n × n) [N·m].
    pub stiffness: Mat<f64>,
    /// Reference semichord b of the reduced frequency k = ωb/U \[m\].
    pub semichord: f64,
    /// Interpolated Q(k) (F_aero = q Q ζ) [N·m / Pa per modal unit].
    pub gaf: GafInterpolant,
    /// Names and in-vacuo shapes of the tracked modes.
    pub labels: ModeLabels,
}

/// Options of the p-k iteration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PkOptions {
    /// Convergence of k: |Δk| ≤ tol·(1 + k) [-].
    pub reduced_frequency_tolerance: f64,
    /// Iterations per root.
    pub max_iterations: usize,
    /// Tolerance of refined flutter / divergence speeds \[m/s\].
    pub velocity_tolerance: f64,
    /// |g| below which a sign change is treated as round-off [-].
    pub damping_tolerance: f64,
}

impl Default for PkOptions {
    fn default() -> Self {
        Self {
            reduced_frequency_tolerance: 1e-9,
            max_iterations: 200,
            velocity_tolerance: 1e-3,
            damping_tolerance: 1e-9,
        }
    }
}

/// One velocity of the p-k history: flight point, sign of the static determinant, and each
/// branch's state with its reduced frequency.
type PkHistoryPoint = (FlightCondition, f64, Vec<(BranchState, f64)>);

/// A converged p-k root.
#[derive(Debug, Clone)]
struct PkRoot {
    lambda: c64,
    shape: Vec<c64>,
    reduced_frequency: f64,
}

struct Solver<'a> {
    problem: &'a PkProblem,
    mass_lu: Lu,
    options: PkOptions,
    omega_ref: f64,
    /// Reduced frequencies below this are evaluated at it: the smallest positive tabulated k
    /// (real roots, k = 0, take their aerodynamic damping Q_I/k there).
    k_floor: f64,
}

impl Solver<'_> {
    fn n(&self) -> usize {
        self.problem.mass.nrows()
    }

    /// First-order system matrix A(k) at flight point `point`.
    fn system(&self, point: &FlightCondition, k: f64, q_buf: &mut Mat<c64>) -> Mat<f64> {
        let n = self.n();
        let p = self.problem;
        let q = point.dynamic_pressure();
        p.gaf.eval_into(k.max(self.k_floor), q_buf);
        let k_eff = k.max(self.k_floor);
        let damping_scale = q * p.semichord / point.velocity / k_eff;
        let rhs = Mat::from_fn(n, 2 * n, |r, c| {
            if c < n {
                p.stiffness[(r, c)] - q * q_buf[(r, c)].re
            } else {
                p.damping[(r, c - n)] - damping_scale * q_buf[(r, c - n)].im
            }
        });
        let x = self.mass_lu.solve(rhs.as_ref());
        Mat::from_fn(2 * n, 2 * n, |r, c| {
            if r < n {
                if c == r + n { 1.0 } else { 0.0 }
            } else {
                -x[(r - n, c)]
            }
        })
    }

    /// The root of the p-k system at reduced frequency `k` that continues the branch `from`
    /// (nearest its prediction at U), and the reduced frequency it implies.
    fn root_at(
        &self,
        point: &FlightCondition,
        from: &BranchState,
        k: f64,
        q_buf: &mut Mat<c64>,
    ) -> Result<(PkRoot, f64)> {
        let n = self.n();
        let u = point.velocity;
        let predicted = from.predict(u);
        let scale = from.lambda.norm() + self.omega_ref;
        let a = self.system(point, k, q_buf);
        let (cands, _) = candidates(a.as_ref(), 0..n, "p-k system matrix")?;
        let best = cands
            .iter()
            .min_by(|x, y| {
                cost(&from.shape, predicted, scale, x).total_cmp(&cost(
                    &from.shape,
                    predicted,
                    scale,
                    y,
                ))
            })
            .ok_or_else(|| AnalysisError::Empty {
                what: format!("p-k roots at U = {u} m/s"),
                minimum: 1,
            })?;
        let reduced_frequency = best.lambda.im.max(0.0) * self.problem.semichord / u;
        Ok((
            PkRoot {
                lambda: best.lambda,
                shape: best.shape.clone(),
                reduced_frequency,
            },
            reduced_frequency.max(self.k_floor),
        ))
    }

    /// Iterates k to consistency for the branch described by `from` (its prediction at U):
    /// fixed-point steps, then secant steps on r(k) = k_root(k) − k; when those wander (the
    /// branch's nearest root switching between two candidates from step to step), a scan of
    /// r over k_start/8 … 8 k_start and bisection of a sign change where r is continuous.
    fn root(&self, point: &FlightCondition, from: &BranchState, k_start: f64) -> Result<PkRoot> {
        let u = point.velocity;
        let mut q_buf = Mat::zeros(self.n(), self.n());
        let tolerance = |k: f64| self.options.reduced_frequency_tolerance * (1.0 + k);
        let mut k = k_start.max(self.k_floor);
        let mut change = f64::INFINITY;
        // Residual r(k) = k_root(k) − k: plain fixed-point steps first, then secant steps on r
        // (the fixed-point map can have slope near or beyond ±1 above the flutter speed).
        let mut last: Option<(f64, f64)> = None;
        for it in 0..self.options.max_iterations {
            let (root, k_new) = self.root_at(point, from, k, &mut q_buf)?;
            let r = k_new - k;
            change = r.abs();
            if change <= tolerance(k) {
                return Ok(root);
            }
            let next = match last {
                Some((k0, r0)) if it >= 8 && r != r0 => {
                    let secant = k - r * (k - k0) / (r - r0);
                    // Keep the step within a factor of the fixed-point step.
                    if secant.is_finite() && (secant - k).abs() <= 4.0 * r.abs() + 1e-12 {
                        secant
                    } else {
                        k + 0.5 * r
                    }
                }
                _ => k_new,
            };
            last = Some((k, r));
            k = next.max(self.k_floor);
        }
        if let Some(root) = self.bracketed_root(point, from, k_start, &mut q_buf)? {
            return Ok(root);
        }
        Err(AnalysisError::NoConvergence {
            what: format!("p-k reduced-frequency iteration at U = {u} m/s"),
            iterations: self.options.max_iterations,
            last_change: change,
        })
    }

    /// The roots of the p-k system at reduced frequency `k` with positive frequency, by
    /// increasing frequency (Nastran's order), and the reduced frequency each implies.
    fn roots_by_frequency(
        &self,
        point: &FlightCondition,
        k: f64,
        q_buf: &mut Mat<c64>,
    ) -> Result<Vec<(Candidate, f64)>> {
        let n = self.n();
        let a = self.system(point, k, q_buf);
        let (mut cands, _) = candidates(a.as_ref(), 0..n, "p-k system matrix")?;
        cands.sort_by(|x, y| x.lambda.im.total_cmp(&y.lambda.im));
        let b = self.problem.semichord / point.velocity;
        Ok(cands
            .into_iter()
            .map(|c| {
                let k_root = (c.lambda.im.max(0.0) * b).max(self.k_floor);
                (c, k_root)
            })
            .collect())
    }

    /// The fallback of [`Self::root`]: each root of the system, in frequency order j, is
    /// followed over 33 reduced frequencies log-spaced over k_start/8 … 8 k_start (from the
    /// floor); a sign change of its r_j(k) = k_j(k) − k is bisected to a consistent root; of
    /// the consistent roots found, the one nearest the branch's prediction is taken.
    fn bracketed_root(
        &self,
        point: &FlightCondition,
        from: &BranchState,
        k_start: f64,
        q_buf: &mut Mat<c64>,
    ) -> Result<Option<PkRoot>> {
        const SAMPLES: usize = 33;
        let centre = k_start.max(self.k_floor).max(1e-4);
        let ks: Vec<f64> = (0..SAMPLES)
            .map(|i| {
                (centre * 8f64.powf(2.0 * i as f64 / (SAMPLES - 1) as f64 - 1.0)).max(self.k_floor)
            })
            .collect();
        let mut r: Vec<Vec<f64>> = Vec::with_capacity(SAMPLES);
        for &k in &ks {
            let roots = self.roots_by_frequency(point, k, q_buf)?;
            r.push(roots.iter().map(|(_, kr)| kr - k).collect());
        }
        let tolerance = |k: f64| self.options.reduced_frequency_tolerance * (1.0 + k);
        let mut found: Vec<PkRoot> = Vec::new();
        let order = r.iter().map(Vec::len).min().unwrap_or(0);
        for j in 0..order {
            for i in 0..SAMPLES - 1 {
                let (r0, r1) = (r[i][j], r[i + 1][j]);
                if r0.signum() == r1.signum() && r0 != 0.0 {
                    continue;
                }
                let (mut lo, mut hi, mut r_lo) = (ks[i], ks[i + 1], r0);
                for _ in 0..80 {
                    let mid = 0.5 * (lo + hi);
                    let roots = self.roots_by_frequency(point, mid, q_buf)?;
                    let Some((cand, k_root)) = roots.get(j) else {
                        break;
                    };
                    let rm = k_root - mid;
                    if rm.abs() <= tolerance(mid) {
                        found.push(PkRoot {
                            lambda: cand.lambda,
                            shape: cand.shape.clone(),
                            reduced_frequency: cand.lambda.im.max(0.0) * self.problem.semichord
                                / point.velocity,
                        });
                        break;
                    }
                    if rm.signum() == r_lo.signum() {
                        (lo, r_lo) = (mid, rm);
                    } else {
                        hi = mid;
                    }
                    if hi - lo <= 1e-15 * hi {
                        break;
                    }
                }
            }
        }
        let predicted = from.predict(point.velocity);
        let scale = from.lambda.norm() + self.omega_ref;
        let cost_of = |root: &PkRoot| {
            cost(
                &from.shape,
                predicted,
                scale,
                &Candidate {
                    lambda: root.lambda,
                    shape: root.shape.clone(),
                    structural_fraction: 1.0,
                },
            )
        };
        Ok(found
            .into_iter()
            .min_by(|x, y| cost_of(x).total_cmp(&cost_of(y))))
    }

    /// Sign of det(K − q Q_R(0)).
    fn static_sign(&self, point: &FlightCondition) -> Result<f64> {
        let a = self.static_matrix(point);
        let e = linalg::eigenvalues(a.as_ref(), "static aeroelastic stiffness")?;
        Ok(determinant_sign(&e))
    }

    fn static_matrix(&self, point: &FlightCondition) -> Mat<f64> {
        let p = self.problem;
        let q0 = p.gaf.eval(0.0);
        let q = point.dynamic_pressure();
        Mat::from_fn(self.n(), self.n(), |r, c| {
            p.stiffness[(r, c)] - q * q0[(r, c)].re
        })
    }
}

/// Rayleigh quotient ω² = φᵀKφ / φᵀMφ of a real shape.
fn rayleigh_frequency(problem: &PkProblem, shape: &[f64]) -> f64 {
    let n = shape.len();
    let (mut num, mut den) = (0.0, 0.0);
    for i in 0..n {
        for j in 0..n {
            num += shape[i] * problem.stiffness[(i, j)] * shape[j];
            den += shape[i] * problem.mass[(i, j)] * shape[j];
        }
    }
    if den > 0.0 {
        (num / den).max(0.0).sqrt()
    } else {
        0.0
    }
}

/// V-g-f curves of the p-k method over `velocities` \[m/s\] (strictly increasing, > 0), with
/// refined flutter and divergence points. The density comes from `schedule`; the GAF table
/// is that of one Mach number (for matched-point analyses iterate Mach with
/// [`crate::iterate_matched_point`]).
///
/// # Errors
/// Bad dimensions or values, a singular mass matrix, or a p-k iteration that does not
/// converge.
pub fn pk_flutter(
    problem: &PkProblem,
    schedule: &FlightSchedule,
    velocities: &[f64],
    options: &PkOptions,
) -> Result<FlutterAnalysis> {
    check_increasing(velocities, "velocities [m/s]", 1)?;
    check_positive(velocities[0], "first velocity of a p-k analysis [m/s]")?;
    check_positive(problem.semichord, "reference semichord [m]")?;
    check_positive(options.velocity_tolerance, "velocity tolerance [m/s]")?;
    schedule.validate()?;
    let n = problem.gaf.dim();
    for (name, m) in [
        ("mass matrix", &problem.mass),
        ("damping matrix", &problem.damping),
        ("stiffness matrix", &problem.stiffness),
    ] {
        if m.nrows() != n || m.ncols() != n {
            return Err(AnalysisError::DimensionMismatch {
                what: name.into(),
                expected: format!("{n}x{n} (the GAF order)"),
                found: format!("{}x{}", m.nrows(), m.ncols()),
            });
        }
        linalg::ensure_finite(m.as_ref(), name)?;
    }
    let labels = &problem.labels;
    labels.validate(n)?;
    let omegas: Vec<f64> = match &labels.frequencies {
        Some(f) => f.clone(),
        None => labels
            .shapes
            .iter()
            .map(|s| rayleigh_frequency(problem, s))
            .collect(),
    };
    let mut solver = Solver {
        problem,
        mass_lu: Lu::factor(problem.mass.as_ref(), "generalized mass matrix")?,
        options: *options,
        omega_ref: 1.0,
        k_floor: problem
            .gaf
            .reduced_frequencies()
            .iter()
            .copied()
            .find(|&k| k > 0.0)
            .unwrap_or(PK_REDUCED_FREQUENCY_FLOOR)
            .max(PK_REDUCED_FREQUENCY_FLOOR),
    };
    solver.omega_ref =
        reference_scale(&omegas.iter().map(|&w| c64::new(0.0, w)).collect::<Vec<_>>());

    let b = problem.semichord;
    let p0 = schedule.at_velocity(velocities[0])?;
    let mut states: Vec<(BranchState, f64)> = Vec::with_capacity(labels.len());
    for (i, shape) in labels.shapes.iter().enumerate() {
        let from = BranchState {
            lambda: c64::new(0.0, omegas[i]),
            previous_lambda: None,
            velocity: velocities[0],
            shape: shape.iter().map(|&x| c64::new(x, 0.0)).collect(),
        };
        let r = solver.root(&p0, &from, omegas[i] * b / velocities[0])?;
        states.push((
            BranchState {
                lambda: r.lambda,
                previous_lambda: None,
                velocity: velocities[0],
                shape: r.shape,
            },
            r.reduced_frequency,
        ));
    }
    let mut history: Vec<PkHistoryPoint> = vec![(p0, solver.static_sign(&p0)?, states.clone())];
    for &u in &velocities[1..] {
        let p = schedule.at_velocity(u)?;
        for (state, k) in states.iter_mut() {
            let r = solver.root(&p, state, *k * state.velocity / u)?;
            state.previous_lambda = Some((state.velocity, state.lambda));
            state.velocity = u;
            state.lambda = r.lambda;
            state.shape = r.shape;
            *k = r.reduced_frequency;
        }
        history.push((p, solver.static_sign(&p)?, states.clone()));
    }

    let osc_tol = 1e-9 * solver.omega_ref;
    let mut flutter = Vec::new();
    let mut divergence = Vec::new();
    for (i, name) in labels.names.iter().enumerate() {
        let g: Vec<f64> = history.iter().map(|h| damping_g(h.2[i].0.lambda)).collect();
        let osc: Vec<bool> = history
            .iter()
            .map(|h| h.2[i].0.lambda.im > osc_tol)
            .collect();
        for (ia, ib) in onset_brackets(&g, &osc, options.damping_tolerance) {
            let (pa, _, ba) = &history[ia];
            let (pb, _, bb) = &history[ib];
            let ((x, kx), (y, _)) = (&ba[i], &bb[i]);
            // Interpolating predictor between the bracket ends, shape from the left end.
            let from = BranchState {
                lambda: y.lambda,
                previous_lambda: Some((pa.velocity, x.lambda)),
                velocity: pb.velocity,
                shape: x.shape.clone(),
            };
            let eval = |u: f64| -> Result<PkRoot> {
                let p = schedule.at_velocity(u)?;
                solver.root(&p, &from, *kx * pa.velocity / u)
            };
            let u = brent(
                |u| eval(u).map(|r| r.lambda.re),
                pa.velocity,
                pb.velocity,
                options.velocity_tolerance,
            )?;
            let r = eval(u)?;
            flutter.push(FlutterCrossing::at(
                &schedule.at_velocity(u)?,
                r.lambda.im / (2.0 * std::f64::consts::PI),
                name.clone(),
            ));
        }
    }
    for pair in history.windows(2) {
        let (pa, sa, _) = &pair[0];
        let (pb, sb, _) = &pair[1];
        if sa != sb && *sa != 0.0 && *sb != 0.0 {
            let positive_at_a = *sa > 0.0;
            let u = bisect_switch(
                |u| Ok((solver.static_sign(&schedule.at_velocity(u)?)? > 0.0) == positive_at_a),
                pa.velocity,
                pb.velocity,
                options.velocity_tolerance,
            )?;
            let point = schedule.at_velocity(u)?;
            let mode = static_label(&solver, &point, labels)?;
            divergence.push(FlutterCrossing::at(&point, 0.0, mode));
        }
    }
    Ok(FlutterAnalysis::assemble(
        FlutterMethod::Pk,
        labels,
        (flutter, divergence),
        history.len(),
        |k, i| {
            let (p, _, s) = &history[k];
            BranchPoint::new(p, s[i].0.lambda, Some(s[i].1))
        },
    ))
}

/// Label of a static divergence: the in-vacuo mode best correlated with the null vector of
/// K − q Q_R(0) (eigenvector of M⁻¹K̃ with the eigenvalue nearest zero).
fn static_label(
    solver: &Solver<'_>,
    point: &FlightCondition,
    labels: &ModeLabels,
) -> Result<String> {
    let k = solver.static_matrix(point);
    let a = solver.mass_lu.solve(k.as_ref());
    let e = linalg::eigen(a.as_ref(), "static aeroelastic stiffness")?;
    let Some(j) = (0..e.eigenvalues.len())
        .min_by(|&x, &y| e.eigenvalues[x].norm().total_cmp(&e.eigenvalues[y].norm()))
    else {
        return Ok(String::new());
    };
    let v: Vec<c64> = (0..a.nrows()).map(|r| e.eigenvectors[(r, j)]).collect();
    Ok(labels
        .shapes
        .iter()
        .enumerate()
        .map(|(i, s)| {
            let s: Vec<c64> = s.iter().map(|&x| c64::new(x, 0.0)).collect();
            (i, modal_assurance(&s, &v))
        })
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .map_or_else(String::new, |(i, _)| labels.names[i].clone()))
}
