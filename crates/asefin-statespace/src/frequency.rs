//! Frequency response G(s) = C (sI − A)⁻¹ B + D, poles and DC gain.
//!
//! [`FrequencyResponse`] reduces A to upper Hessenberg form A = Q H Qᵀ once
//! ([`asefin_core::linalg::Hessenberg`]) and keeps B̃ = Qᵀ B and C̃ = C Q; each frequency then
//! costs one O(n²) shifted Hessenberg solve (sI − H) X = B̃ plus the products C̃ X + D
//! (Laub, "Efficient multivariable frequency response computations", IEEE TAC 26(2), 1981).
//! The per-frequency evaluation [`FrequencyResponse::eval_s_into`] writes into caller
//! buffers and allocates nothing; [`FrequencyResponse::eval_many`] runs long frequency lists
//! in parallel on rayon, one workspace per worker.

use crate::{Result, StateSpaceError};
use asefin_core::linalg::{self, Hessenberg, Lu};
use asefin_core::{CoreError, Mat, MatMut, StateSpace, c64};
use rayon::prelude::*;

/// Frequency lists at least this long are evaluated in parallel by [`FrequencyResponse::eval_many`].
const PARALLEL_THRESHOLD: usize = 64;

/// Precomputed frequency-response evaluator of one state-space system.
#[derive(Debug, Clone)]
pub struct FrequencyResponse {
    hessenberg: Hessenberg,
    b_hess: Mat<c64>,
    c_hess: Mat<c64>,
    d: Mat<f64>,
    /// Input names of the system (columns of G).
    pub input_names: Vec<String>,
    /// Output names of the system (rows of G).
    pub output_names: Vec<String>,
}

/// Scratch buffers of one frequency evaluation (see [`FrequencyResponse::workspace`]).
#[derive(Debug, Clone)]
pub struct FrequencyResponseWorkspace {
    work: Vec<c64>,
    rhs: Mat<c64>,
}

/// One SISO channel's Bode data.
#[derive(Debug, Clone, PartialEq)]
pub struct Bode {
    /// Angular frequencies ω \[rad/s\].
    pub omega: Vec<f64>,
    /// Magnitude |G(iω)| [output unit / input unit].
    pub magnitude: Vec<f64>,
    /// Phase arg G(iω), unwrapped (continuous along the list, starting in (−180°, 180°]) \[deg\].
    pub phase_deg: Vec<f64>,
}

impl FrequencyResponse {
    /// Reduces `g` once (O(n³)); afterwards every frequency costs O(n²).
    pub fn new(g: &StateSpace) -> Result<Self> {
        let mut a = g.a.clone();
        let scale = balance(&mut a);
        let hessenberg = Hessenberg::reduce(a.as_ref())?;
        let q = linalg::to_complex(hessenberg.q.as_ref());
        let b = Mat::from_fn(g.nstates(), g.ninputs(), |i, j| {
            c64::new(g.b[(i, j)] / scale[i], 0.0)
        });
        let c = Mat::from_fn(g.noutputs(), g.nstates(), |i, j| {
            c64::new(g.c[(i, j)] * scale[j], 0.0)
        });
        let b_hess = q.transpose() * b;
        let c_hess = c * &q;
        Ok(Self {
            hessenberg,
            b_hess,
            c_hess,
            d: g.d.clone(),
            input_names: g.input_names.clone(),
            output_names: g.output_names.clone(),
        })
    }

    /// Number of inputs (columns of G).
    pub fn ninputs(&self) -> usize {
        self.d.ncols()
    }

    /// Number of outputs (rows of G).
    pub fn noutputs(&self) -> usize {
        self.d.nrows()
    }

    /// Scratch buffers for [`FrequencyResponse::eval_s_into`].
    pub fn workspace(&self) -> FrequencyResponseWorkspace {
        let n = self.hessenberg.dim();
        FrequencyResponseWorkspace {
            work: Vec::with_capacity(n * n + n),
            rhs: Mat::zeros(n, self.ninputs()),
        }
    }

    /// Writes G(s) (p × m) into `out` without allocating.
    ///
    /// # Errors
    /// [`StateSpaceError::AtPole`] when s is an eigenvalue of A to working precision,
    /// [`StateSpaceError::DimensionMismatch`] for a wrongly sized `out`.
    pub fn eval_s_into(
        &self,
        s: c64,
        mut out: MatMut<'_, c64>,
        ws: &mut FrequencyResponseWorkspace,
    ) -> Result<()> {
        let (p, m, n) = (self.noutputs(), self.ninputs(), self.hessenberg.dim());
        if out.nrows() != p || out.ncols() != m {
            return Err(StateSpaceError::DimensionMismatch {
                what: "frequency response output buffer".into(),
                expected: format!("{p}x{m}"),
                found: format!("{}x{}", out.nrows(), out.ncols()),
            });
        }
        if ws.rhs.nrows() != n || ws.rhs.ncols() != m {
            *ws = self.workspace();
        }
        ws.rhs.copy_from(&self.b_hess);
        self.hessenberg
            .solve_shifted(s, ws.rhs.as_mut(), &mut ws.work)
            .map_err(|e| match e {
                CoreError::Singular { .. } => StateSpaceError::AtPole { s: s.to_string() },
                other => StateSpaceError::Core(other),
            })?;
        for j in 0..m {
            for i in 0..p {
                let mut acc = c64::new(self.d[(i, j)], 0.0);
                for k in 0..n {
                    acc += self.c_hess[(i, k)] * ws.rhs[(k, j)];
                }
                out[(i, j)] = acc;
            }
        }
        Ok(())
    }

    /// G(s) at a complex Laplace variable s \[rad/s\].
    pub fn eval_s(&self, s: c64) -> Result<Mat<c64>> {
        let mut out = Mat::zeros(self.noutputs(), self.ninputs());
        let mut ws = self.workspace();
        self.eval_s_into(s, out.as_mut(), &mut ws)?;
        Ok(out)
    }

    /// G(iω) at the angular frequency ω \[rad/s\].
    pub fn eval(&self, omega: f64) -> Result<Mat<c64>> {
        self.eval_s(c64::new(0.0, omega))
    }

    /// G(iω) at every ω of the list \[rad/s\]; lists of 64 or more run in parallel on rayon
    /// (one workspace per worker, nothing allocated per frequency except the result).
    pub fn eval_many(&self, omegas: &[f64]) -> Result<Vec<Mat<c64>>> {
        let one = |ws: &mut FrequencyResponseWorkspace, w: &f64| -> Result<Mat<c64>> {
            let mut out = Mat::zeros(self.noutputs(), self.ninputs());
            self.eval_s_into(c64::new(0.0, *w), out.as_mut(), ws)?;
            Ok(out)
        };
        if omegas.len() >= PARALLEL_THRESHOLD {
            omegas
                .par_iter()
                .map_init(|| self.workspace(), one)
                .collect()
        } else {
            let mut ws = self.workspace();
            omegas.iter().map(|w| one(&mut ws, w)).collect()
        }
    }

    /// The channel G_{output,input}(iω) at every ω \[rad/s\].
    pub fn eval_channel_many(
        &self,
        omegas: &[f64],
        input: usize,
        output: usize,
    ) -> Result<Vec<c64>> {
        self.check_channel(input, output)?;
        Ok(self
            .eval_many(omegas)?
            .into_iter()
            .map(|g| g[(output, input)])
            .collect())
    }

    /// Bode data (magnitude, unwrapped phase in degrees) of the channel input → output.
    pub fn bode(&self, omegas: &[f64], input: usize, output: usize) -> Result<Bode> {
        let values = self.eval_channel_many(omegas, input, output)?;
        let magnitude = values.iter().map(|z| z.norm()).collect();
        let wrapped: Vec<f64> = values.iter().map(|z| z.arg().to_degrees()).collect();
        Ok(Bode {
            omega: omegas.to_vec(),
            magnitude,
            phase_deg: unwrap_phase_deg(&wrapped),
        })
    }

    fn check_channel(&self, input: usize, output: usize) -> Result<()> {
        if input >= self.ninputs() {
            return Err(StateSpaceError::DimensionMismatch {
                what: "frequency response input index".into(),
                expected: format!("< {}", self.ninputs()),
                found: input.to_string(),
            });
        }
        if output >= self.noutputs() {
            return Err(StateSpaceError::DimensionMismatch {
                what: "frequency response output index".into(),
                expected: format!("< {}", self.noutputs()),
                found: output.to_string(),
            });
        }
        Ok(())
    }
}

/// Diagonal balancing by powers of 2 (the one implementation lives in asefin-core).
pub use asefin_core::linalg::balance;

/// Bode data of the channel `input` → `output` of `g` at the angular frequencies `omegas`
/// \[rad/s\] (see [`FrequencyResponse::bode`]).
pub fn bode(g: &StateSpace, omegas: &[f64], input: usize, output: usize) -> Result<Bode> {
    FrequencyResponse::new(g)?.bode(omegas, input, output)
}

/// Removes the ±360° jumps of a phase sequence \[deg\]: each value is shifted by a multiple of 360° to lie within 180° of the previous one.
pub fn unwrap_phase_deg(wrapped: &[f64]) -> Vec<f64> {
    let mut out: Vec<f64> = Vec::with_capacity(wrapped.len());
    for &p in wrapped {
        let v = match out.last() {
            Some(&q) => p + 360.0 * ((q - p) / 360.0).round(),
            None => p,
        };
        out.push(v);
    }
    out
}

/// Poles of `g`: the eigenvalues of A \[rad/s\] (computed on the balanced A, see [`balance`]),
/// sorted by real part, then imaginary part.
pub fn poles(g: &StateSpace) -> Result<Vec<c64>> {
    let mut a = g.a.clone();
    balance(&mut a);
    let mut p = linalg::eigenvalues(a.as_ref(), "state matrix A")?;
    p.sort_by(|x, y| x.re.total_cmp(&y.re).then(x.im.total_cmp(&y.im)));
    Ok(p)
}

/// Steady-state gain G(0) = D − C A⁻¹ B.
///
/// # Errors
/// [`StateSpaceError::AtPole`] when A is singular (a pole at s = 0, e.g. an integrator).
pub fn dc_gain(g: &StateSpace) -> Result<Mat<f64>> {
    if g.nstates() == 0 {
        return Ok(g.d.clone());
    }
    let lu = Lu::factor(g.a.as_ref(), "state matrix A")
        .map_err(|_| StateSpaceError::AtPole { s: "0".into() })?;
    let x = lu.solve(g.b.as_ref());
    Ok(&g.d - &g.c * x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn phase_unwrapping_removes_jumps() {
        let u = unwrap_phase_deg(&[170.0, -170.0, -100.0, 100.0, -10.0]);
        assert_eq!(u, vec![170.0, 190.0, 260.0, 100.0, -10.0]);
    }

    /// 1/(s + 2) at s = iω equals (2 − iω)/(4 + ω²) (closed form).
    #[test]
    fn first_order_lag_response() {
        let g = StateSpace::new(
            Mat::from_fn(1, 1, |_, _| -2.0),
            Mat::from_fn(1, 1, |_, _| 1.0),
            Mat::from_fn(1, 1, |_, _| 1.0),
            Mat::zeros(1, 1),
        )
        .unwrap();
        let fr = FrequencyResponse::new(&g).unwrap();
        let omegas: Vec<f64> = (0..100).map(|i| 0.1 * i as f64).collect();
        let many = fr.eval_many(&omegas).unwrap();
        for (w, gw) in omegas.iter().zip(&many) {
            let exact = c64::new(2.0, -w) / (4.0 + w * w);
            assert!((gw[(0, 0)] - exact).norm() < 1e-15);
        }
        let b = fr.bode(&[1e-3, 2.0, 1e4], 0, 0).unwrap();
        assert!((b.phase_deg[1] + 45.0).abs() < 1e-12);
        assert!((b.phase_deg[2] + (5e3f64).atan().to_degrees()).abs() < 1e-10);
        assert!((dc_gain(&g).unwrap()[(0, 0)] - 0.5).abs() < 1e-15);
        assert!(matches!(
            fr.eval_s(c64::new(-2.0, 0.0)),
            Err(StateSpaceError::AtPole { .. })
        ));
    }
}
