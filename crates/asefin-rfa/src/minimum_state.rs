//! Karpel's minimum-state rational function approximation (Karpel 1990; Tiffany & Adams 1988).
//!
//! Q̂(p) = A0 + A1·p + A2·p² + D·(p·I − R)⁻¹·E·p, R = diag(−γ_1 … −γ_L), γ_j > 0,
//! with D (n_out × L) and E (L × n_in) real: L aerodynamic states shared by all modes, against
//! N·n_in for Roger's form with N lags. Term by term, D·(p·I − R)⁻¹·E·p = Σ_j d_j e_jᵀ·p/(p + γ_j),
//! i.e. Roger's form with rank-one lag matrices, so a Roger fit with N lags is the minimum-state
//! fit with each β_n repeated min(n_out, n_in) times (its "Roger-equivalent case"; a lag matrix
//! has at most that rank).
//!
//! The fit is Karpel's alternating least squares for fixed roots γ_j: with E fixed the model is
//! linear in (A0, A1, A2, D), one least-squares problem per GAF row; with D fixed it is linear
//! in (A0, A1, A2, E), one per GAF column. Each half-step minimizes the same weighted objective
//! J = Σ_l Σ_ij w_ij(k_l)²·|Q̂_ij(i·k_l) − Q_ij(k_l)|², so J never increases. After each E-step
//! the rows of E are scaled to unit norm (and the columns of D inversely), which leaves Q̂
//! unchanged. Plain alternation converges linearly and slowly in flat valleys, so each
//! iteration also tries the extrapolated E + α·(E − E_previous) (a line search in the manner of
//! Bro's for alternating least squares, R. Bro, PhD thesis, Univ. Amsterdam 1998) and keeps it
//! only when its D-step gives a lower J; α grows by 1.5 on success (up to 20) and halves on
//! failure (down to 0.25). The start is the Roger fit with the distinct roots, each lag matrix split by its
//! leading singular pairs (as many as the root's multiplicity) into columns of D and rows of E.

use crate::RationalApproximation;
use crate::data::{Table, lag_term};
use crate::error::{Result, RfaError};
use crate::lsq::constrained_least_squares;
use crate::report::{FitReport, FitWarning, table_warnings};
use crate::roger::{RogerOptions, default_lags, fit_roger_checked};
use crate::serde_mat;
use crate::weighting::Weighting;
use asefin_core::linalg::symmetric_eigen;
use asefin_core::{Mat, c64};
use serde::{Deserialize, Serialize};

/// Options of a minimum-state fit.
#[derive(Debug, Clone, PartialEq)]
pub struct MinimumStateOptions {
    /// Number L of aerodynamic states (0: the length of `initial_roots`).
    pub states: usize,
    /// Roots γ_j > 0 of R = diag(−γ_j) [-]; a root may repeat up to min(n_out, n_in) times. Empty: L roots
    /// from [`default_lags`] over the table's k range.
    pub initial_roots: Vec<f64>,
    /// Largest number of alternating iterations (one E-step and two D-steps each: the plain and
    /// the extrapolated one). Default 500.
    pub iterations: usize,
    /// Stop when an iteration lowers J by less than this fraction. Default 1e-8.
    pub tolerance: f64,
    /// Least-squares weights (element weights matter here: all elements share D and E).
    pub weighting: Weighting,
    /// Fit exactly at k = 0 (A0 = Re Q(0)); needs k = 0 in the table. Default true.
    pub exact_at_zero: bool,
    /// Start value of E (L × n_in) instead of the Roger-based start.
    pub initial_e: Option<Mat<f64>>,
}

impl Default for MinimumStateOptions {
    fn default() -> Self {
        Self {
            states: 0,
            initial_roots: Vec::new(),
            iterations: 500,
            tolerance: 1e-8,
            weighting: Weighting::uniform(),
            exact_at_zero: true,
            initial_e: None,
        }
    }
}

impl MinimumStateOptions {
    /// Options for `states` aerodynamic states with default roots.
    pub fn with_states(states: usize) -> Self {
        Self {
            states,
            ..Self::default()
        }
    }

    /// Options with the given roots γ_j (L = their number).
    pub fn with_roots(roots: impl Into<Vec<f64>>) -> Self {
        let initial_roots = roots.into();
        Self {
            states: initial_roots.len(),
            initial_roots,
            ..Self::default()
        }
    }

    /// Sets the iteration limit and the relative tolerance on the decrease of J.
    pub fn iterations(mut self, iterations: usize, tolerance: f64) -> Self {
        self.iterations = iterations;
        self.tolerance = tolerance;
        self
    }

    /// Replaces the weights.
    pub fn weighting(mut self, weighting: Weighting) -> Self {
        self.weighting = weighting;
        self
    }

    /// Sets whether the fit is exact at k = 0.
    pub fn exact_at_zero(mut self, exact: bool) -> Self {
        self.exact_at_zero = exact;
        self
    }

    /// Starts the iteration from the given E (L × n_in).
    pub fn initial_e(mut self, e: Mat<f64>) -> Self {
        self.initial_e = Some(e);
        self
    }
}

/// A minimum-state approximation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "MinimumStateFitData")]
pub struct MinimumStateFit {
    /// Roots γ_j of R = diag(−γ_j) [-].
    pub roots: Vec<f64>,
    /// A0 (n_out × n_in).
    #[serde(with = "serde_mat::one")]
    pub a0: Mat<f64>,
    /// A1 (per unit p).
    #[serde(with = "serde_mat::one")]
    pub a1: Mat<f64>,
    /// A2 (per unit p²).
    #[serde(with = "serde_mat::one")]
    pub a2: Mat<f64>,
    /// D (n_out × L).
    #[serde(with = "serde_mat::one")]
    pub d: Mat<f64>,
    /// E (L × n_in).
    #[serde(with = "serde_mat::one")]
    pub e: Mat<f64>,
    /// Alternating iterations run.
    pub iterations: usize,
    /// Whether the relative decrease of J fell below the tolerance.
    pub converged: bool,
    /// Fit quality against the table.
    pub report: FitReport,
}

/// The JSON form of [`MinimumStateFit`] before its consistency checks.
#[derive(Deserialize)]
struct MinimumStateFitData {
    roots: Vec<f64>,
    #[serde(with = "serde_mat::one")]
    a0: Mat<f64>,
    #[serde(with = "serde_mat::one")]
    a1: Mat<f64>,
    #[serde(with = "serde_mat::one")]
    a2: Mat<f64>,
    #[serde(with = "serde_mat::one")]
    d: Mat<f64>,
    #[serde(with = "serde_mat::one")]
    e: Mat<f64>,
    iterations: usize,
    converged: bool,
    report: FitReport,
}

impl TryFrom<MinimumStateFitData> for MinimumStateFit {
    type Error = RfaError;

    /// Checks a read fit: positive roots, A0/A1/A2 of one non-empty shape n_out × n_in,
    /// D n_out × L and E L × n_in.
    fn try_from(f: MinimumStateFitData) -> Result<Self> {
        for (index, &value) in f.roots.iter().enumerate() {
            if !(value.is_finite() && value > 0.0) {
                return Err(RfaError::NonPositiveLag { index, value });
            }
        }
        let (r, c, l) = (f.a0.nrows(), f.a0.ncols(), f.roots.len());
        let ok = r > 0
            && c > 0
            && [&f.a1, &f.a2]
                .iter()
                .all(|a| a.nrows() == r && a.ncols() == c)
            && f.d.nrows() == r
            && f.d.ncols() == l
            && f.e.nrows() == l
            && f.e.ncols() == c;
        if !ok {
            return Err(RfaError::InvalidOption {
                what: "minimum-state matrices".into(),
                value: format!(
                    "A0 {r}x{c}, A1 {}x{}, A2 {}x{}, D {}x{}, E {}x{}, {l} roots",
                    f.a1.nrows(),
                    f.a1.ncols(),
                    f.a2.nrows(),
                    f.a2.ncols(),
                    f.d.nrows(),
                    f.d.ncols(),
                    f.e.nrows(),
                    f.e.ncols()
                ),
                expected: "A0, A1, A2 n_out x n_in, D n_out x L, E L x n_in".into(),
            });
        }
        Ok(Self {
            roots: f.roots,
            a0: f.a0,
            a1: f.a1,
            a2: f.a2,
            d: f.d,
            e: f.e,
            iterations: f.iterations,
            converged: f.converged,
            report: f.report,
        })
    }
}

impl MinimumStateFit {
    /// A minimum-state model Q̂(p) = A0 + A1·p + A2·p² + D·(p·I − R)⁻¹·E·p, R = diag(−γ_j), given
    /// by its roots γ_j > 0 [-] and matrices instead of fitted; its report is
    /// [`FitReport::not_fitted`], `iterations` 0 and `converged` true.
    ///
    /// # Errors
    /// As reading a fit: non-positive roots, inconsistent shapes.
    pub fn from_coefficients(
        roots: Vec<f64>,
        a0: Mat<f64>,
        a1: Mat<f64>,
        a2: Mat<f64>,
        d: Mat<f64>,
        e: Mat<f64>,
    ) -> Result<Self> {
        let report = FitReport::not_fitted(a0.nrows(), a0.ncols());
        Self::try_from(MinimumStateFitData {
            roots,
            a0,
            a1,
            a2,
            d,
            e,
            iterations: 0,
            converged: true,
            report,
        })
    }

    /// Q̂(p) = A0 + A1·p + A2·p² + D·(p·I − R)⁻¹·E·p.
    pub fn evaluate(&self, p: c64) -> Mat<c64> {
        evaluate_ms(
            &self.a0,
            &self.a1,
            &self.a2,
            &self.d,
            &self.e,
            &self.roots,
            p,
        )
    }

    /// R = diag(−γ_j) (L × L) [-]; the state equation in time is
    /// ẋ = (U/b)·R·x + E·ζ̇, aerodynamic force q·(… + D·x).
    pub fn r_matrix(&self) -> Mat<f64> {
        let l = self.roots.len();
        Mat::from_fn(l, l, |i, j| if i == j { -self.roots[i] } else { 0.0 })
    }

    /// Aerodynamic states L.
    pub fn aero_states(&self) -> usize {
        self.roots.len()
    }
}

impl RationalApproximation for MinimumStateFit {
    fn method(&self) -> &'static str {
        "minimum-state"
    }
    fn evaluate(&self, p: c64) -> Mat<c64> {
        MinimumStateFit::evaluate(self, p)
    }
    fn aero_states(&self) -> usize {
        self.roots.len()
    }
    fn roots(&self) -> &[f64] {
        &self.roots
    }
    fn report(&self) -> &FitReport {
        &self.report
    }
}

fn evaluate_ms(
    a0: &Mat<f64>,
    a1: &Mat<f64>,
    a2: &Mat<f64>,
    d: &Mat<f64>,
    e: &Mat<f64>,
    roots: &[f64],
    p: c64,
) -> Mat<c64> {
    let g: Vec<c64> = roots.iter().map(|&r| lag_term(p, r)).collect();
    Mat::from_fn(a0.nrows(), a0.ncols(), |i, j| {
        let lag: c64 = (0..roots.len())
            .map(|s| g[s] * (d[(i, s)] * e[(s, j)]))
            .sum();
        a0[(i, j)] + p * a1[(i, j)] + p * p * a2[(i, j)] + lag
    })
}

/// Fits the minimum-state form to the table Q(k_l) by alternating least squares.
///
/// # Errors
/// The table and weight errors of [`crate::fit_roger`]; [`RfaError::NonPositiveLag`] for a root
/// γ_j ≤ 0; [`RfaError::InvalidOption`] for L = 0, a root repeated more than min(n_out, n_in) times, an
/// `initial_e` of the wrong shape or an invalid tolerance; [`RfaError::NotEnoughData`] when a
/// half-step has fewer equations than unknowns.
pub fn fit_minimum_state(
    reduced_frequencies: &[f64],
    matrices: &[Mat<c64>],
    options: &MinimumStateOptions,
) -> Result<MinimumStateFit> {
    let table = Table::new(reduced_frequencies, matrices)?;
    let (rows, cols) = (table.rows, table.cols);
    let states = if options.states == 0 {
        options.initial_roots.len()
    } else {
        options.states
    };
    let invalid = |what: &str, value: String, expected: &str| RfaError::InvalidOption {
        what: what.into(),
        value,
        expected: expected.into(),
    };
    if states == 0 {
        return Err(invalid(
            "states",
            "0".into(),
            "at least one aerodynamic state",
        ));
    }
    let roots = if options.initial_roots.is_empty() {
        default_lags(table.positive_range().1, states)?
    } else if options.initial_roots.len() != states {
        return Err(invalid(
            "initial_roots",
            format!("{} roots", options.initial_roots.len()),
            &format!("one root per state ({states})"),
        ));
    } else {
        options.initial_roots.clone()
    };
    for (index, &value) in roots.iter().enumerate() {
        if !(value.is_finite() && value > 0.0) {
            return Err(RfaError::NonPositiveLag { index, value });
        }
    }
    if !(options.tolerance.is_finite() && options.tolerance >= 0.0) {
        return Err(invalid(
            "tolerance",
            options.tolerance.to_string(),
            "finite and non-negative",
        ));
    }
    // Distinct roots and their multiplicities.
    let mut distinct: Vec<(f64, Vec<usize>)> = Vec::new();
    for (s, &r) in roots.iter().enumerate() {
        match distinct
            .iter_mut()
            .find(|(v, _)| (v - r).abs() <= crate::LAG_SEPARATION * v.max(r))
        {
            Some((_, members)) => members.push(s),
            None => distinct.push((r, vec![s])),
        }
    }
    let max_copies = rows.min(cols);
    if let Some((r, m)) = distinct.iter().find(|(_, m)| m.len() > max_copies) {
        return Err(invalid(
            "initial_roots",
            format!("root {r} repeated {} times", m.len()),
            &format!(
                "each root at most min(n_out, n_in) = {max_copies} times (a lag matrix has no higher rank)"
            ),
        ));
    }
    let weights = options.weighting.evaluate(&table)?;
    let zero = if options.exact_at_zero {
        Some(
            table
                .zero_index()
                .ok_or(RfaError::ConstraintPointNotInTable {
                    reduced_frequency: 0.0,
                    nearest: table.positive_range().0,
                })?,
        )
    } else {
        None
    };
    let fit_samples: Vec<usize> = (0..table.k.len()).filter(|&l| Some(l) != zero).collect();
    let poly_first = usize::from(zero.is_some());
    let n_poly = 3 - poly_first;
    let eq: usize = fit_samples
        .iter()
        .map(|&l| if table.k[l] == 0.0 { 1 } else { 2 })
        .sum();
    for (equations, unknowns) in [
        (eq * cols, n_poly * cols + states),
        (eq * rows, n_poly * rows + states),
    ] {
        if equations < unknowns {
            return Err(RfaError::NotEnoughData {
                method: "minimum-state".into(),
                equations,
                unknowns,
                frequencies: table.k.len(),
            });
        }
    }

    let a0_fixed = zero.map(|z| Mat::from_fn(rows, cols, |i, j| table.q[z][(i, j)].re));
    let mut e = match &options.initial_e {
        Some(e0) => {
            if e0.nrows() != states || e0.ncols() != cols {
                return Err(invalid(
                    "initial_e",
                    format!("{}x{}", e0.nrows(), e0.ncols()),
                    &format!("a {states}x{cols} matrix"),
                ));
            }
            e0.clone()
        }
        None => roger_start(&table, &distinct, states, options)?,
    };
    // Sample data: basis φ_t (t = 0, 1, 2), lag terms g_s and targets (Q − fixed A0).
    let phi: Vec<[c64; 3]> = table
        .k
        .iter()
        .map(|&k| {
            let p = c64::new(0.0, k);
            [c64::new(1.0, 0.0), p, p * p]
        })
        .collect();
    let g: Vec<Vec<c64>> = table
        .k
        .iter()
        .map(|&k| {
            roots
                .iter()
                .map(|&r| lag_term(c64::new(0.0, k), r))
                .collect()
        })
        .collect();
    let target = |l: usize, i: usize, j: usize| {
        table.q[l][(i, j)] - a0_fixed.as_ref().map_or(0.0, |a| a[(i, j)])
    };

    // Variable projection: for fixed D and E the polynomial coefficients of each element solve
    // their own small least-squares problem, so they are projected out once: with the weighted
    // polynomial basis P_ij (2m × n_poly) and P⊥ = I − P P⁺, every element keeps
    // h_s = P⊥(w·g_s) (2m × L) and c = P⊥(w·target); then
    // J = Σ_ij ‖c_ij − Σ_s D_is E_sj h_s,ij‖² + const, and the D- and E-steps are problems in D
    // or E alone (L unknowns per GAF row or column).
    let n_el = rows * cols;
    let m2 = 2 * fit_samples.len();
    let mut basis_poly = Mat::<f64>::zeros(m2, n_poly);
    let mut rhs = Mat::<f64>::zeros(m2, states + 1);
    let mut h: Vec<Mat<f64>> = Vec::with_capacity(n_el);
    let mut c: Vec<Vec<f64>> = Vec::with_capacity(n_el);
    let mut poly_rcond = 1.0_f64;
    // The weighted polynomial basis P_ij of element (i, j): rows 2r and 2r + 1 hold the real and
    // imaginary parts at fit sample r.
    let fill_basis = |basis: &mut Mat<f64>, i: usize, j: usize| {
        for (r, &l) in fit_samples.iter().enumerate() {
            let w = weights[l][(i, j)];
            for t in 0..n_poly {
                let f = w * phi[l][poly_first + t];
                basis[(2 * r, t)] = f.re;
                basis[(2 * r + 1, t)] = f.im;
            }
        }
    };
    for e_idx in 0..n_el {
        let (i, j) = (e_idx % rows, e_idx / rows);
        fill_basis(&mut basis_poly, i, j);
        for (r, &l) in fit_samples.iter().enumerate() {
            let w = weights[l][(i, j)];
            for s in 0..states {
                let f = w * g[l][s];
                rhs[(2 * r, s)] = f.re;
                rhs[(2 * r + 1, s)] = f.im;
            }
            let t = w * target(l, i, j);
            rhs[(2 * r, states)] = t.re;
            rhs[(2 * r + 1, states)] = t.im;
        }
        let sol = constrained_least_squares(
            basis_poly.as_ref(),
            rhs.as_ref(),
            None,
            "minimum-state polynomial part",
        )?;
        poly_rcond = poly_rcond.min(sol.rcond);
        let resid = &rhs - &basis_poly * &sol.x;
        h.push(resid.subcols(0, states).to_owned());
        c.push((0..m2).map(|r| resid[(r, states)]).collect());
    }
    let reduced_objective = |d: &Mat<f64>, e: &Mat<f64>| -> f64 {
        let mut sum = 0.0;
        for e_idx in 0..n_el {
            let (i, j) = (e_idx % rows, e_idx / rows);
            for r in 0..m2 {
                let mut v = c[e_idx][r];
                for s in 0..states {
                    v -= d[(i, s)] * e[(s, j)] * h[e_idx][(r, s)];
                }
                sum += v * v;
            }
        }
        sum
    };
    let scale_sq: f64 = c.iter().flatten().map(|v| v * v).sum();
    // One half of the alternating least squares: for each `outer` index o, the `states`
    // unknowns x_o minimizing Σ_q ‖c_e − Σ_s (known(q, s) h_s,e) x_os‖² over the `inner`
    // indices q (e = element(o, q)): the D-step has o = GAF row, known = E; the E-step
    // o = GAF column, known = D.
    let half_step = |outer: usize,
                     inner: usize,
                     element: &dyn Fn(usize, usize) -> usize,
                     known: &dyn Fn(usize, usize) -> f64,
                     what: &str|
     -> Result<(Vec<Vec<f64>>, f64)> {
        let mut rcond = 1.0_f64;
        let mut m = Mat::<f64>::zeros(m2 * inner, states);
        let mut b = Mat::<f64>::zeros(m2 * inner, 1);
        let mut x = Vec::with_capacity(outer);
        for o in 0..outer {
            for q in 0..inner {
                let e_idx = element(o, q);
                for r in 0..m2 {
                    for s in 0..states {
                        m[(q * m2 + r, s)] = known(q, s) * h[e_idx][(r, s)];
                    }
                    b[(q * m2 + r, 0)] = c[e_idx][r];
                }
            }
            let sol = constrained_least_squares(m.as_ref(), b.as_ref(), None, what)?;
            rcond = rcond.min(sol.rcond);
            x.push((0..states).map(|s| sol.x[(s, 0)]).collect::<Vec<f64>>());
        }
        Ok((x, rcond))
    };
    // D-step: for each GAF row i, min over D[i, :] of Σ_j ‖c_ij − Σ_s D_is (E_sj h_s,ij)‖².
    let d_step = |e: &Mat<f64>| -> Result<(Mat<f64>, f64)> {
        let (x, rcond) = half_step(
            rows,
            cols,
            &|i, j| i + j * rows,
            &|j, s| e[(s, j)],
            "minimum-state D-step",
        )?;
        Ok((Mat::from_fn(rows, states, |i, s| x[i][s]), rcond))
    };
    // E-step: for each GAF column j, min over E[:, j] of Σ_i ‖c_ij − Σ_s (D_is h_s,ij) E_sj‖²;
    // the rows of E come back with unit norm (the D-step that follows absorbs the scale).
    let e_step = |d: &Mat<f64>| -> Result<(Mat<f64>, f64)> {
        let (x, rcond) = half_step(
            cols,
            rows,
            &|j, i| i + j * rows,
            &|i, s| d[(i, s)],
            "minimum-state E-step",
        )?;
        let mut e = Mat::from_fn(states, cols, |s, j| x[j][s]);
        normalize(&mut Mat::zeros(0, states), &mut e);
        Ok((e, rcond))
    };

    normalize(&mut Mat::zeros(0, states), &mut e);
    let (mut d, mut worst_rcond) = d_step(&e)?;
    let mut j_now = reduced_objective(&d, &e);
    let (mut iterations, mut converged, mut last_change) =
        (0, j_now <= 1e-26 * scale_sq, f64::INFINITY);
    let mut step = 1.0_f64;
    while !converged && iterations < options.iterations {
        iterations += 1;
        let (e_new, rc_e) = e_step(&d)?;
        // Plain alternating step: D-step on the new E.
        let (d1, rc1) = d_step(&e_new)?;
        let j1 = reduced_objective(&d1, &e_new);
        // Extrapolated step along the last change of E (Bro's line search for alternating
        // least squares); kept only when it lowers J further, so J still never increases.
        let mut e_ext = Mat::from_fn(states, cols, |s, jj| {
            e_new[(s, jj)] + step * (e_new[(s, jj)] - e[(s, jj)])
        });
        normalize(&mut Mat::zeros(0, states), &mut e_ext);
        let (d2, rc2) = d_step(&e_ext)?;
        let j2 = reduced_objective(&d2, &e_ext);
        let j_prev = j_now;
        if j2 < j1 {
            (d, e, j_now, worst_rcond) = (d2, e_ext, j2, rc_e.min(rc2));
            step = (step * 1.5).min(20.0);
        } else {
            (d, e, j_now, worst_rcond) = (d1, e_new, j1, rc_e.min(rc1));
            step = (step * 0.5).max(0.25);
        }
        last_change = if j_prev > 0.0 {
            (j_prev - j_now) / j_prev
        } else {
            0.0
        };
        if j_now <= 1e-26 * scale_sq || last_change.abs() < options.tolerance {
            converged = true;
        }
    }
    // The polynomial coefficients for the final D and E, element by element.
    let mut poly = [
        Mat::<f64>::zeros(rows, cols),
        Mat::zeros(rows, cols),
        Mat::zeros(rows, cols),
    ];
    if let Some(a0) = &a0_fixed {
        poly[0] = a0.clone();
    }
    let mut b = Mat::<f64>::zeros(m2, 1);
    for e_idx in 0..n_el {
        let (i, j) = (e_idx % rows, e_idx / rows);
        fill_basis(&mut basis_poly, i, j);
        for (r, &l) in fit_samples.iter().enumerate() {
            let w = weights[l][(i, j)];
            let lag: c64 = (0..states).map(|s| g[l][s] * (d[(i, s)] * e[(s, j)])).sum();
            let t = w * (target(l, i, j) - lag);
            b[(2 * r, 0)] = t.re;
            b[(2 * r + 1, 0)] = t.im;
        }
        let sol = constrained_least_squares(
            basis_poly.as_ref(),
            b.as_ref(),
            None,
            "minimum-state polynomial part",
        )?;
        for t in 0..n_poly {
            poly[poly_first + t][(i, j)] = sol.x[(t, 0)];
        }
    }
    let worst_rcond = worst_rcond.min(poly_rcond);
    let mut warnings = table_warnings(&table, &roots);
    if !converged {
        warnings.push(FitWarning::NotConverged {
            iterations,
            last_change,
        });
    }
    let [a0, a1, a2] = poly;
    let condition = if worst_rcond > 0.0 {
        1.0 / worst_rcond
    } else {
        f64::INFINITY
    };
    let report = FitReport::measure(
        &table,
        &weights,
        |p| evaluate_ms(&a0, &a1, &a2, &d, &e, &roots, p),
        condition,
        warnings,
    );
    Ok(MinimumStateFit {
        roots,
        a0,
        a1,
        a2,
        d,
        e,
        iterations,
        converged,
        report,
    })
}

/// Scales the rows of E to unit norm and the columns of D inversely (D·diag(g)·E unchanged).
fn normalize(d: &mut Mat<f64>, e: &mut Mat<f64>) {
    for s in 0..e.nrows() {
        let norm = (0..e.ncols())
            .map(|j| e[(s, j)] * e[(s, j)])
            .sum::<f64>()
            .sqrt();
        if norm > 0.0 {
            for j in 0..e.ncols() {
                e[(s, j)] /= norm;
            }
            for i in 0..d.nrows() {
                d[(i, s)] *= norm;
            }
        }
    }
}

/// Start value of E: Roger fit with the distinct roots; each lag matrix A (n_out × n_in) gives
/// the rows of E of its root as its leading right singular vectors (eigenvectors of AᵀA).
fn roger_start(
    table: &Table<'_>,
    distinct: &[(f64, Vec<usize>)],
    states: usize,
    options: &MinimumStateOptions,
) -> Result<Mat<f64>> {
    let lags: Vec<f64> = distinct.iter().map(|(r, _)| *r).collect();
    let roger_options = RogerOptions {
        lags: lags.clone(),
        lag_count: lags.len(),
        weighting: options.weighting.clone(),
        exact_at_zero: options.exact_at_zero,
        exact_at: Vec::new(),
    };
    let roger = fit_roger_checked(table, &lags, &roger_options)?;
    let cols = table.cols;
    let mut e = Mat::<f64>::zeros(states, cols);
    for (n, (_, members)) in distinct.iter().enumerate() {
        let a = &roger.coefficients[3 + n];
        let ata = a.transpose() * a;
        let eig = symmetric_eigen(ata.as_ref(), "lag matrix AᵀA")?;
        for (rank, &s) in members.iter().enumerate() {
            let v = cols - 1 - rank; // eigenvalues ascending: largest last
            for j in 0..cols {
                e[(s, j)] = eig.eigenvectors[(j, v)];
            }
        }
    }
    Ok(e)
}
