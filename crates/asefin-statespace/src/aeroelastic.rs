//! The Karpel aeroelastic state space of the fin with hinge-moment output (paper eqs 4–18).
//!
//! Partitioned modal equations (eq 4) with the hinge rotation ζ_c as the prescribed input:
//!
//! ```text
//! (5)  (s²M_cs − qQ̄_cs) ζ_s + (s²M_cc − qQ̄_cc) ζ_c = T_fin
//! (6)  (s²M_ss + sC_ss + K_ss − qQ̄_ss) ζ_s + (s²M_sc − qQ̄_sc) ζ_c = 0
//! (7)  T_hinge@fin = −T_fin
//! (8)  Q̄(s) = A₀ + A₁(sb/U) + A₂(sb/U)² + Σₙ A_{n+2} s/(s + (U/b)βₙ)
//! ```
//!
//! Aeroelastic matrices (the unnumbered definitions after eq 8), [`AeroelasticMatrices`]:
//! M̄ = M − (ρb²/2)A₂, C̄ = C − (ρbU/2)A₁, K̄ = K − (ρU²/2)A₀ (every block cc, cs, sc, ss;
//! C_cc = C_cs = K_cc = K_cs = 0).
//!
//! Lag states (eqs 9, 10): for each lag n, the elastic-equation lags
//! ζ_{s,an} = s/(s + (U/b)βₙ)·(A_{n+2,ss}ζ_s + A_{n+2,sc}ζ_c) (n_s states) and the hinge-moment
//! lag ζ_{c,an} = s/(s + (U/b)βₙ)·(A_{n+2,cs}ζ_s + A_{n+2,cc}ζ_c) (one state), i.e.
//! ζ̇_{·,an} = −(U/b)βₙ ζ_{·,an} + A_{n+2,··} ζ̇.
//!
//! State equation (eq 11, corrected — see docs/theory.md (asefin-statespace section)):
//! z = [ζ_s, ζ̇_s, ζ_{s,a1}…ζ_{s,aN}, ζ_{c,a1}…ζ_{c,aN}], u = [ζ_c, ζ̇_c, ζ̈_c],
//!
//! ```text
//! ζ̈_s = M̄_ss⁻¹ (−K̄_ss ζ_s − C̄_ss ζ̇_s + q D_s ζ_{s,a} − K̄_sc ζ_c − C̄_sc ζ̇_c − M̄_sc ζ̈_c)
//! ```
//!
//! Outputs: ζ_s (`zeta_s_1`…), grid displacements x = φ_as ζ_s + φ_ac ζ_c (eq 12), the fin-root
//! angle ζ_c + φ_root·ζ_s and the hinge moment (eqs 13–18)
//!
//! ```text
//! T_hinge@fin = −M̄_cs ζ̈_s − C̄_cs ζ̇_s − K̄_cs ζ_s + q D_c ζ_{c,a} − M̄_cc ζ̈_c − C̄_cc ζ̇_c − K̄_cc ζ_c
//! ```
//!
//! with ζ̈_s replaced by the state equation (C_hinge, D_hinge of eqs 17–18).
//!
//! The same assembly accepts minimum-state coefficients (Karpel, "Design for active flutter
//! suppression and gust alleviation using state-space aeroelastic modeling", J. Aircraft 19(3),
//! 1982; Karpel, "Time-domain aeroservoelastic modeling using weighted unsteady aerodynamic
//! forces", J. Guidance 13(1), 1990): Q̄(p) = A₀ + A₁p + A₂p² + D (pI − R)⁻¹ E p, one set of lag
//! states x_a shared by all equations, ẋ_a = (U/b) R x_a + E ζ̇.

use crate::interconnect::norm1;
use crate::{FlightCondition, Result, StateSpaceError};
use asefin_core::linalg::{Cholesky, Lu};
use asefin_core::{CoreError, Mat, MatRef, StateSpace, c64};

/// Reciprocal condition (1-norm, relative to max(‖M̄_ss‖, ‖M_ss‖)) below which the aeroelastic
/// mass M̄_ss is declared singular.
const MASS_RCOND_MIN: f64 = 1e-12;

/// Name of the input ζ_c, the fin rotation at the transmission output \[rad\] (positive nose-up).
pub const ZETA_C: &str = "zeta_c";
/// Name of the input ζ̇_c [rad/s].
pub const ZETA_C_DOT: &str = "zeta_c_dot";
/// Name of the input ζ̈_c [rad/s²].
pub const ZETA_C_DDOT: &str = "zeta_c_ddot";
/// Name of the output T_hinge@fin [N·m] (eq 7: the moment the fin exerts on the transmission
/// output, positive about +y = nose-up).
pub const HINGE_MOMENT: &str = "hinge_moment";
/// Name of the output ζ_c + Σ φ_root,i ζ_s,i, the fin-root rotation \[rad\] (AEM2 sensor).
pub const FIN_ROOT_ANGLE: &str = "fin_root_angle";

/// Physical displacements of named grid degrees of freedom per mode (eq 12).
#[derive(Debug, Clone, PartialEq)]
pub struct OutputShapes {
    /// One name per output row (e.g. `"tip_le_z"`).
    pub names: Vec<String>,
    /// n_out × (1 + n_s) mode shapes [m/modal unit or rad/modal unit]: column 0 is the hinge
    /// mode φ_ac, columns 1… the elastic modes φ_as.
    pub shapes: Mat<f64>,
}

/// The partitioned modal structural model (eq 4): index c = the rigid hinge mode ζ_c, index s =
/// the n_s elastic modes computed with the transmission output clamped.
///
/// M_sc = M_csᵀ (symmetric mass); K_cc = K_cs = C_cc = C_cs = 0 by construction of ζ_c.
#[derive(Debug, Clone, PartialEq)]
pub struct StructuralPartition {
    /// Hinge-mode generalized mass M_cc, the fin inertia about the hinge axis [kg·m²].
    pub m_cc: f64,
    /// Inertial coupling M_cs (1 × n_s) [kg·m²/modal unit].
    pub m_cs: Mat<f64>,
    /// Elastic generalized mass M_ss (n_s × n_s).
    pub m_ss: Mat<f64>,
    /// Elastic generalized damping C_ss (n_s × n_s) [per second].
    pub c_ss: Mat<f64>,
    /// Elastic generalized stiffness K_ss (n_s × n_s).
    pub k_ss: Mat<f64>,
    /// Shaft rotation at the fin root per elastic mode, φ_s,root (n_s) [rad/modal unit].
    pub root_rotation: Vec<f64>,
    /// Optional physical outputs (eq 12).
    pub output_shapes: Option<OutputShapes>,
}

/// Roger RFA coefficients (eq 8) of the full (1 + n_s) × (1 + n_s) GAF, index 0 = hinge mode.
#[derive(Debug, Clone, PartialEq)]
pub struct RogerCoefficients {
    /// Reference semichord b of the reduced frequency k = ωb/U \[m\].
    pub reference_semichord: f64,
    /// Lag roots βₙ (> 0, nondimensional: poles at s = −(U/b)βₙ).
    pub lags: Vec<f64>,
    /// A₀, A₁, A₂, A₃ … A_{N+2} [force·length/modal unit], each (1 + n_s) × (1 + n_s).
    pub coefficients: Vec<Mat<f64>>,
}

/// Minimum-state RFA coefficients: Q̄(p) = A₀ + A₁p + A₂p² + D (pI − R)⁻¹ E p, R = diag(r).
#[derive(Debug, Clone, PartialEq)]
pub struct MinimumStateCoefficients {
    /// Reference semichord b \[m\].
    pub reference_semichord: f64,
    /// A₀ ((1 + n_s) × (1 + n_s)).
    pub a0: Mat<f64>,
    /// A₁ ((1 + n_s) × (1 + n_s)).
    pub a1: Mat<f64>,
    /// A₂ ((1 + n_s) × (1 + n_s)).
    pub a2: Mat<f64>,
    /// D ((1 + n_s) × n_lag), row 0 = hinge equation.
    pub d: Mat<f64>,
    /// Diagonal of R (n_lag entries, each < 0, nondimensional: poles at s = (U/b)rⱼ).
    pub r: Vec<f64>,
    /// E (n_lag × (1 + n_s)), column 0 = hinge mode.
    pub e: Mat<f64>,
}

/// The aeroelastic matrices of the paper (definitions after eq 8), full (1 + n_s) square,
/// index 0 = hinge mode: the cc, cs, sc, ss blocks are the paper's M̄_cc, M̄_cs, ….
#[derive(Debug, Clone, PartialEq)]
pub struct AeroelasticMatrices {
    /// Aeroelastic mass M̄ = M − (ρb²/2)A₂.
    pub aeroelastic_mass: Mat<f64>,
    /// Aeroelastic damping C̄ = C − (ρbU/2)A₁.
    pub aeroelastic_damping: Mat<f64>,
    /// Aeroelastic stiffness K̄ = K − (ρU²/2)A₀.
    pub aeroelastic_stiffness: Mat<f64>,
}

fn mismatch(what: impl Into<String>, expected: String, found: String) -> StateSpaceError {
    StateSpaceError::DimensionMismatch {
        what: what.into(),
        expected,
        found,
    }
}

fn check_shape(m: MatRef<'_, f64>, what: &str, r: usize, c: usize) -> Result<()> {
    if m.nrows() != r || m.ncols() != c {
        return Err(mismatch(
            what,
            format!("{r}x{c}"),
            format!("{}x{}", m.nrows(), m.ncols()),
        ));
    }
    asefin_core::linalg::ensure_finite(m, what)?;
    Ok(())
}

fn check_semichord(b: f64) -> Result<()> {
    if !(b.is_finite() && b > 0.0) {
        return Err(StateSpaceError::InvalidParameter {
            what: "reference semichord [m]".into(),
            value: b,
            expected: "a finite value > 0".into(),
        });
    }
    Ok(())
}

impl StructuralPartition {
    /// Number of elastic modes n_s.
    pub fn n_elastic(&self) -> usize {
        self.m_ss.nrows()
    }

    /// Full modal mass [[M_cc, M_cs], [M_csᵀ, M_ss]] ((1 + n_s) square).
    pub fn mass(&self) -> Mat<f64> {
        let ns = self.n_elastic();
        Mat::from_fn(ns + 1, ns + 1, |i, j| match (i, j) {
            (0, 0) => self.m_cc,
            (0, j) => self.m_cs[(0, j - 1)],
            (i, 0) => self.m_cs[(0, i - 1)],
            (i, j) => self.m_ss[(i - 1, j - 1)],
        })
    }

    /// Full modal damping with zero hinge row and column.
    pub fn damping(&self) -> Mat<f64> {
        bordered(self.c_ss.as_ref())
    }

    /// Full modal stiffness with zero hinge row and column.
    pub fn stiffness(&self) -> Mat<f64> {
        bordered(self.k_ss.as_ref())
    }

    /// Checks shapes, finiteness and that the full modal mass is positive definite.
    pub fn validate(&self) -> Result<()> {
        let ns = self.n_elastic();
        if !(self.m_cc.is_finite() && self.m_cc > 0.0) {
            return Err(StateSpaceError::InvalidParameter {
                what: "hinge-mode mass M_cc [kg·m²]".into(),
                value: self.m_cc,
                expected: "a finite value > 0".into(),
            });
        }
        check_shape(self.m_ss.as_ref(), "elastic mass M_ss", ns, ns)?;
        check_shape(self.m_cs.as_ref(), "inertial coupling M_cs", 1, ns)?;
        check_shape(self.c_ss.as_ref(), "elastic damping C_ss", ns, ns)?;
        check_shape(self.k_ss.as_ref(), "elastic stiffness K_ss", ns, ns)?;
        if self.root_rotation.len() != ns {
            return Err(mismatch(
                "fin-root rotation per elastic mode",
                ns.to_string(),
                self.root_rotation.len().to_string(),
            ));
        }
        if let Some(&bad) = self.root_rotation.iter().find(|v| !v.is_finite()) {
            return Err(StateSpaceError::InvalidParameter {
                what: "fin-root rotation [rad/modal unit]".into(),
                value: bad,
                expected: "a finite value".into(),
            });
        }
        if let Some(out) = &self.output_shapes {
            check_shape(
                out.shapes.as_ref(),
                "output mode shapes",
                out.names.len(),
                ns + 1,
            )?;
        }
        Cholesky::factor(
            self.mass().as_ref(),
            "structural modal mass [M_cc M_cs; M_sc M_ss]",
        )?;
        Ok(())
    }
}

fn bordered(a: MatRef<'_, f64>) -> Mat<f64> {
    let n = a.nrows() + 1;
    Mat::from_fn(n, n, |i, j| {
        if i == 0 || j == 0 {
            0.0
        } else {
            a[(i - 1, j - 1)]
        }
    })
}

impl RogerCoefficients {
    /// Number of lag terms N.
    pub fn n_lags(&self) -> usize {
        self.lags.len()
    }

    /// Checks b > 0, βₙ > 0, N + 3 coefficient matrices each `n_modes` square.
    pub fn validate(&self, n_modes: usize) -> Result<()> {
        check_semichord(self.reference_semichord)?;
        for &beta in &self.lags {
            if !(beta.is_finite() && beta > 0.0) {
                return Err(StateSpaceError::InvalidParameter {
                    what: "Roger lag root β [-]".into(),
                    value: beta,
                    expected: "a finite value > 0".into(),
                });
            }
        }
        if self.coefficients.len() != self.lags.len() + 3 {
            return Err(mismatch(
                "Roger coefficient matrices (A0, A1, A2 and one per lag)",
                (self.lags.len() + 3).to_string(),
                self.coefficients.len().to_string(),
            ));
        }
        for (i, a) in self.coefficients.iter().enumerate() {
            check_shape(
                a.as_ref(),
                &format!("Roger coefficient A{i}"),
                n_modes,
                n_modes,
            )?;
        }
        Ok(())
    }

    /// Q̄ at the reduced Laplace variable p = sb/U (eq 8 with the corrected pole).
    ///
    /// # Errors
    /// As [`RogerCoefficients::validate`] (the mode count is taken from A₀).
    pub fn eval(&self, p: c64) -> Result<Mat<c64>> {
        let a = &self.coefficients;
        let n = a.first().map_or(0, |m| m.nrows());
        self.validate(n)?;
        Ok(Mat::from_fn(n, n, |i, j| {
            let mut q = a[0][(i, j)] + p * a[1][(i, j)] + p * p * a[2][(i, j)];
            for (l, beta) in self.lags.iter().enumerate() {
                q += p / (p + beta) * a[l + 3][(i, j)];
            }
            q
        }))
    }
}

impl MinimumStateCoefficients {
    /// Number of aerodynamic lag states.
    pub fn n_lags(&self) -> usize {
        self.r.len()
    }

    /// Checks b > 0, rⱼ < 0 and the shapes for `n_modes` = 1 + n_s modes.
    pub fn validate(&self, n_modes: usize) -> Result<()> {
        check_semichord(self.reference_semichord)?;
        let nl = self.r.len();
        for &r in &self.r {
            if !(r.is_finite() && r < 0.0) {
                return Err(StateSpaceError::InvalidParameter {
                    what: "minimum-state lag root r (diagonal of R) [-]".into(),
                    value: r,
                    expected: "a finite value < 0".into(),
                });
            }
        }
        check_shape(self.a0.as_ref(), "minimum-state A0", n_modes, n_modes)?;
        check_shape(self.a1.as_ref(), "minimum-state A1", n_modes, n_modes)?;
        check_shape(self.a2.as_ref(), "minimum-state A2", n_modes, n_modes)?;
        check_shape(self.d.as_ref(), "minimum-state D", n_modes, nl)?;
        check_shape(self.e.as_ref(), "minimum-state E", nl, n_modes)?;
        Ok(())
    }

    /// Q̄ at the reduced Laplace variable p = sb/U.
    ///
    /// # Errors
    /// As [`MinimumStateCoefficients::validate`] (the mode count is taken from A₀).
    pub fn eval(&self, p: c64) -> Result<Mat<c64>> {
        let n = self.a0.nrows();
        self.validate(n)?;
        Ok(Mat::from_fn(n, n, |i, j| {
            let mut q = self.a0[(i, j)] + p * self.a1[(i, j)] + p * p * self.a2[(i, j)];
            for l in 0..self.r.len() {
                q += self.d[(i, l)] * p / (p - self.r[l]) * self.e[(l, j)];
            }
            q
        }))
    }
}

impl AeroelasticMatrices {
    /// M̄, C̄, K̄ for the structure, the quasi-steady RFA terms A₀, A₁, A₂, the reference
    /// semichord b \[m\] and the flight condition (definitions after eq 8).
    ///
    /// # Errors
    /// An invalid structure ([`StructuralPartition::validate`]), a coefficient that is not
    /// (1 + n_s) square or a non-positive semichord.
    pub fn new(
        structure: &StructuralPartition,
        a0: MatRef<'_, f64>,
        a1: MatRef<'_, f64>,
        a2: MatRef<'_, f64>,
        reference_semichord: f64,
        flight: &FlightCondition,
    ) -> Result<Self> {
        structure.validate()?;
        let n_modes = structure.n_elastic() + 1;
        check_semichord(reference_semichord)?;
        check_shape(a0, "RFA coefficient A0", n_modes, n_modes)?;
        check_shape(a1, "RFA coefficient A1", n_modes, n_modes)?;
        check_shape(a2, "RFA coefficient A2", n_modes, n_modes)?;
        let (rho, u, b) = (flight.density, flight.velocity, reference_semichord);
        let q = flight.dynamic_pressure();
        let mass = structure.mass();
        let ns1 = mass.nrows();
        let mut damping = Mat::zeros(ns1, ns1);
        let mut stiffness = Mat::zeros(ns1, ns1);
        for j in 1..ns1 {
            for i in 1..ns1 {
                damping[(i, j)] = structure.c_ss[(i - 1, j - 1)];
                stiffness[(i, j)] = structure.k_ss[(i - 1, j - 1)];
            }
        }
        let (m2, c1) = (0.5 * rho * b * b, 0.5 * rho * b * u);
        Ok(Self {
            aeroelastic_mass: Mat::from_fn(ns1, ns1, |i, j| mass[(i, j)] - m2 * a2[(i, j)]),
            aeroelastic_damping: Mat::from_fn(ns1, ns1, |i, j| damping[(i, j)] - c1 * a1[(i, j)]),
            aeroelastic_stiffness: Mat::from_fn(ns1, ns1, |i, j| {
                stiffness[(i, j)] - q * a0[(i, j)]
            }),
        })
    }
}

/// Lag-state description shared by the Roger and minimum-state assemblies:
/// ẋ = a x + e_s ζ̇_s + e_c ζ̇_c; the elastic equation receives q d_s x, the hinge moment q d_c x.
struct LagStates {
    a: Mat<f64>,
    e_s: Mat<f64>,
    e_c: Vec<f64>,
    d_s: Mat<f64>,
    d_c: Vec<f64>,
    names: Vec<String>,
}

/// The Karpel aeroelastic state space from Roger coefficients (eqs 4–18, typos corrected).
///
/// State z = [ζ_s (`zeta_s_i`), ζ̇_s (`zeta_s_dot_i`), elastic lags (`lag_n_zeta_s_i`),
/// hinge-moment lags (`lag_n_hinge`)] (n_s(2 + N) + N states); inputs [`ZETA_C`],
/// [`ZETA_C_DOT`], [`ZETA_C_DDOT`]; outputs `zeta_s_1…`, the grid names of
/// [`StructuralPartition::output_shapes`], [`FIN_ROOT_ANGLE`], [`HINGE_MOMENT`].
/// Nothing is refitted: only the flight-dependent scalings and M̄_ss⁻¹ are computed.
///
/// # Errors
/// Invalid shapes or values, or a singular aeroelastic mass M̄_ss.
pub fn aeroelastic_state_space(
    structure: &StructuralPartition,
    rfa: &RogerCoefficients,
    flight: &FlightCondition,
) -> Result<StateSpace> {
    structure.validate()?;
    let ns = structure.n_elastic();
    rfa.validate(ns + 1)?;
    let b = rfa.reference_semichord;
    let a = &rfa.coefficients;
    let matrices = AeroelasticMatrices::new(
        structure,
        a[0].as_ref(),
        a[1].as_ref(),
        a[2].as_ref(),
        b,
        flight,
    )?;
    let nlag = rfa.n_lags();
    let nl = nlag * (ns + 1);
    let u_over_b = flight.velocity / b;
    let mut lag = LagStates {
        a: Mat::zeros(nl, nl),
        e_s: Mat::zeros(nl, ns),
        e_c: vec![0.0; nl],
        d_s: Mat::zeros(ns, nl),
        d_c: vec![0.0; nl],
        names: Vec::with_capacity(nl),
    };
    for (n, beta) in rfa.lags.iter().enumerate() {
        let an = &a[n + 3];
        for i in 0..ns {
            let row = n * ns + i;
            lag.a[(row, row)] = -u_over_b * beta;
            for j in 0..ns {
                lag.e_s[(row, j)] = an[(i + 1, j + 1)];
            }
            lag.e_c[row] = an[(i + 1, 0)];
            lag.d_s[(i, row)] = 1.0;
        }
    }
    for n in 1..=nlag {
        lag.names
            .extend((1..=ns).map(|i| format!("lag_{n}_zeta_s_{i}")));
    }
    for (n, beta) in rfa.lags.iter().enumerate() {
        let an = &a[n + 3];
        let row = nlag * ns + n;
        lag.a[(row, row)] = -u_over_b * beta;
        for j in 0..ns {
            lag.e_s[(row, j)] = an[(0, j + 1)];
        }
        lag.e_c[row] = an[(0, 0)];
        lag.d_c[row] = 1.0;
        lag.names.push(format!("lag_{}_hinge", n + 1));
    }
    assemble(structure, &matrices, &lag, flight)
}

/// The aeroelastic state space from minimum-state coefficients: z = [ζ_s, ζ̇_s, x_a
/// (`lag_j`)], the same inputs and outputs as [`aeroelastic_state_space`].
///
/// # Errors
/// Invalid shapes or values, or a singular aeroelastic mass M̄_ss.
pub fn aeroelastic_state_space_minimum_state(
    structure: &StructuralPartition,
    rfa: &MinimumStateCoefficients,
    flight: &FlightCondition,
) -> Result<StateSpace> {
    structure.validate()?;
    let ns = structure.n_elastic();
    rfa.validate(ns + 1)?;
    let b = rfa.reference_semichord;
    let matrices = AeroelasticMatrices::new(
        structure,
        rfa.a0.as_ref(),
        rfa.a1.as_ref(),
        rfa.a2.as_ref(),
        b,
        flight,
    )?;
    let nl = rfa.n_lags();
    let u_over_b = flight.velocity / b;
    let lag = LagStates {
        a: Mat::from_fn(
            nl,
            nl,
            |i, j| if i == j { u_over_b * rfa.r[i] } else { 0.0 },
        ),
        e_s: Mat::from_fn(nl, ns, |i, j| rfa.e[(i, j + 1)]),
        e_c: (0..nl).map(|i| rfa.e[(i, 0)]).collect(),
        d_s: Mat::from_fn(ns, nl, |i, j| rfa.d[(i + 1, j)]),
        d_c: (0..nl).map(|j| rfa.d[(0, j)]).collect(),
        names: (1..=nl).map(|j| format!("lag_{j}")).collect(),
    };
    assemble(structure, &matrices, &lag, flight)
}

/// Eqs (11)–(18) from the aeroelastic matrices and the lag-state description.
fn assemble(
    structure: &StructuralPartition,
    m: &AeroelasticMatrices,
    lag: &LagStates,
    flight: &FlightCondition,
) -> Result<StateSpace> {
    let ns = structure.n_elastic();
    let nl = lag.a.nrows();
    let n = 2 * ns + nl;
    let q = flight.dynamic_pressure();
    let (mb, cb, kb) = (
        &m.aeroelastic_mass,
        &m.aeroelastic_damping,
        &m.aeroelastic_stiffness,
    );
    // X = M̄_ss⁻¹ [−K̄_ss, −C̄_ss, q D_s] (n_s × n), Y = M̄_ss⁻¹ [−K̄_sc, −C̄_sc, −M̄_sc] (n_s × 3).
    let mut x = Mat::zeros(ns, n);
    let mut y = Mat::zeros(ns, 3);
    if ns > 0 {
        for i in 0..ns {
            for j in 0..ns {
                x[(i, j)] = -kb[(i + 1, j + 1)];
                x[(i, ns + j)] = -cb[(i + 1, j + 1)];
            }
            for j in 0..nl {
                x[(i, 2 * ns + j)] = q * lag.d_s[(i, j)];
            }
            y[(i, 0)] = -kb[(i + 1, 0)];
            y[(i, 1)] = -cb[(i + 1, 0)];
            y[(i, 2)] = -mb[(i + 1, 0)];
        }
        let mss = mb.as_ref().submatrix(1, 1, ns, ns);
        let what = format!(
            "aeroelastic mass M̄_ss = M_ss − (ρb²/2)A2_ss at ρ = {} kg/m³, U = {} m/s",
            flight.density, flight.velocity
        );
        let lu = Lu::factor(mss, &what)?;
        // Singular relative to the structural mass too (M̄_ss ≈ 0 passes a pivot-ratio test).
        let inverse = lu.solve(Mat::<f64>::identity(ns, ns).as_ref());
        let reference = norm1(mss).max(norm1(structure.m_ss.as_ref()));
        let rcond = 1.0 / (norm1(inverse.as_ref()) * reference);
        if rcond.is_nan() || rcond < MASS_RCOND_MIN {
            return Err(StateSpaceError::Core(CoreError::Singular { what, rcond }));
        }
        lu.solve_in_place(x.as_mut());
        lu.solve_in_place(y.as_mut());
    }
    let mut a = Mat::zeros(n, n);
    let mut bm = Mat::zeros(n, 3);
    for i in 0..ns {
        a[(i, ns + i)] = 1.0;
        for j in 0..n {
            a[(ns + i, j)] = x[(i, j)];
        }
        for j in 0..3 {
            bm[(ns + i, j)] = y[(i, j)];
        }
    }
    for i in 0..nl {
        for j in 0..ns {
            a[(2 * ns + i, ns + j)] = lag.e_s[(i, j)];
        }
        for j in 0..nl {
            a[(2 * ns + i, 2 * ns + j)] = lag.a[(i, j)];
        }
        bm[(2 * ns + i, 1)] = lag.e_c[i];
    }
    let grid = structure.output_shapes.as_ref();
    let ngrid = grid.map_or(0, |g| g.names.len());
    let p = ns + ngrid + 2;
    let mut c = Mat::zeros(p, n);
    let mut d = Mat::zeros(p, 3);
    for i in 0..ns {
        c[(i, i)] = 1.0;
    }
    if let Some(g) = grid {
        for r in 0..ngrid {
            for j in 0..ns {
                c[(ns + r, j)] = g.shapes[(r, j + 1)];
            }
            d[(ns + r, 0)] = g.shapes[(r, 0)];
        }
    }
    let root = ns + ngrid;
    for j in 0..ns {
        c[(root, j)] = structure.root_rotation[j];
    }
    d[(root, 0)] = 1.0;
    // Hinge moment (eqs 17, 18): [−K̄_cs, −C̄_cs, q D_c] − M̄_cs X and [−K̄_cc, −C̄_cc, −M̄_cc] − M̄_cs Y.
    let h = root + 1;
    for j in 0..ns {
        c[(h, j)] = -kb[(0, j + 1)];
        c[(h, ns + j)] = -cb[(0, j + 1)];
    }
    for j in 0..nl {
        c[(h, 2 * ns + j)] = q * lag.d_c[j];
    }
    d[(h, 0)] = -kb[(0, 0)];
    d[(h, 1)] = -cb[(0, 0)];
    d[(h, 2)] = -mb[(0, 0)];
    for k in 0..ns {
        let mcs = mb[(0, k + 1)];
        if mcs != 0.0 {
            for j in 0..n {
                c[(h, j)] -= mcs * x[(k, j)];
            }
            for j in 0..3 {
                d[(h, j)] -= mcs * y[(k, j)];
            }
        }
    }
    let mut state_names: Vec<String> = (1..=ns).map(|i| format!("zeta_s_{i}")).collect();
    state_names.extend((1..=ns).map(|i| format!("zeta_s_dot_{i}")));
    state_names.extend(lag.names.iter().cloned());
    let mut output_names: Vec<String> = (1..=ns).map(|i| format!("zeta_s_{i}")).collect();
    if let Some(g) = grid {
        output_names.extend(g.names.iter().cloned());
    }
    output_names.push(FIN_ROOT_ANGLE.into());
    output_names.push(HINGE_MOMENT.into());
    Ok(StateSpace {
        a,
        b: bm,
        c,
        d,
        state_names,
        input_names: vec![ZETA_C.into(), ZETA_C_DOT.into(), ZETA_C_DDOT.into()],
        output_names,
    })
}
