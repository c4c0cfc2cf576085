//! Eqs (9)–(18): the aeroelastic matrices M̄, C̄, K̄ (definitions after eq 8), the lag states
//! of either RFA form, and the state equation with the ζ_s, grid, fin-root-angle and hinge-moment
//! outputs.

use super::partition::{StructuralPartition, check_semichord, check_shape};
use super::{FIN_ROOT_ANGLE, HINGE_MOMENT, ZETA_C, ZETA_C_DDOT, ZETA_C_DOT};
use crate::interconnect::norm1;
use crate::{FlightCondition, Result, StateSpaceError};
use asefin_core::linalg::Lu;
use asefin_core::{CoreError, Mat, MatRef, StateSpace};
use asefin_rfa::{MinimumStateFit, RogerFit};

/// Reciprocal condition (1-norm, relative to max(‖M̄_ss‖, ‖M_ss‖)) below which the aeroelastic
/// mass M̄_ss is declared singular.
const MASS_RCOND_MIN: f64 = 1e-12;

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
        Ok(Self::unchecked(
            structure,
            a0,
            a1,
            a2,
            reference_semichord,
            flight,
        ))
    }

    /// [`AeroelasticMatrices::new`] for inputs already checked (by [`super::AeroelasticModel::new`]).
    pub(super) fn unchecked(
        structure: &StructuralPartition,
        a0: MatRef<'_, f64>,
        a1: MatRef<'_, f64>,
        a2: MatRef<'_, f64>,
        reference_semichord: f64,
        flight: &FlightCondition,
    ) -> Self {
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
        Self {
            aeroelastic_mass: Mat::from_fn(ns1, ns1, |i, j| mass[(i, j)] - m2 * a2[(i, j)]),
            aeroelastic_damping: Mat::from_fn(ns1, ns1, |i, j| damping[(i, j)] - c1 * a1[(i, j)]),
            aeroelastic_stiffness: Mat::from_fn(ns1, ns1, |i, j| {
                stiffness[(i, j)] - q * a0[(i, j)]
            }),
        }
    }
}

/// Lag-state description shared by the Roger and minimum-state assemblies:
/// ẋ = a x + e_s ζ̇_s + e_c ζ̇_c; the elastic equation receives q d_s x, the hinge moment q d_c x.
pub(super) struct LagStates {
    a: Mat<f64>,
    e_s: Mat<f64>,
    e_c: Vec<f64>,
    d_s: Mat<f64>,
    d_c: Vec<f64>,
    names: Vec<String>,
}

/// The Roger lag states (eqs 9, 10): per lag n, n_s elastic-equation states then (after all
/// of them) one hinge-moment state per lag, poles −(U/b)βₙ.
pub(super) fn roger_lag_states(rfa: &RogerFit, ns: usize, u_over_b: f64) -> LagStates {
    let a = &rfa.coefficients;
    let nlag = rfa.lags.len();
    let nl = nlag * (ns + 1);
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
    lag
}

/// The minimum-state lag states x_a (`lag_j`): ẋ_a = (U/b) R x_a + E ζ̇ with R = diag(−γⱼ).
pub(super) fn minimum_state_lag_states(
    rfa: &MinimumStateFit,
    ns: usize,
    u_over_b: f64,
) -> LagStates {
    let nl = rfa.roots.len();
    LagStates {
        a: Mat::from_fn(nl, nl, |i, j| {
            if i == j {
                u_over_b * -rfa.roots[i]
            } else {
                0.0
            }
        }),
        e_s: Mat::from_fn(nl, ns, |i, j| rfa.e[(i, j + 1)]),
        e_c: (0..nl).map(|i| rfa.e[(i, 0)]).collect(),
        d_s: Mat::from_fn(ns, nl, |i, j| rfa.d[(i + 1, j)]),
        d_c: (0..nl).map(|j| rfa.d[(0, j)]).collect(),
        names: (1..=nl).map(|j| format!("lag_{j}")).collect(),
    }
}

/// Eqs (11)–(18) from the aeroelastic matrices and the lag-state description.
pub(super) fn assemble(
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
